<?xml version="1.0" encoding="UTF-8"?>
<!-- An invalid goal model for the collbing-org tests: a precedes cycle and an unknown goal. -->
<goalModel name="bad">
  <goal name="Root" type="and">
    <goal name="A"><precedes target="B"/></goal>
    <goal name="B"><precedes target="A"/></goal>
    <goal name="C"><trigger event="e" target="Ghost"/></goal>
  </goal>
</goalModel>
