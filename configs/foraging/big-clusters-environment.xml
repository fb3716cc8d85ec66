<?xml version="1.0" encoding="UTF-8"?>
<!-- Foraging, not tuned on: the 20 x 20 m arena and twelve-cell nest of
     big-scattered-environment.xml, with the items in two clusters far from the nest: eight food
     round (4, 16) in the north-west and four ore round (16, 16) in the north-east. With
     team12-agents.xml. -->
<environment name="Foraging-big-clusters" seed="1">
  <arena width="20" height="20" wallThickness="0.5"/>
  <physics turnSeconds="0.1" stepsPerTurn="6" velocityIterations="8" positionIterations="3"/>
  <robots radius="0.25" maxSpeed="1.0"/>
  <blocks size="0.3" groundFriction="0.6">
    <block type="food" x="3.2" y="15.4"/>
    <block type="food" x="4.0" y="15.2"/>
    <block type="food" x="4.8" y="15.6"/>
    <block type="food" x="3.4" y="16.3"/>
    <block type="food" x="4.3" y="16.1"/>
    <block type="food" x="5.0" y="16.6"/>
    <block type="food" x="3.7" y="17.1"/>
    <block type="food" x="4.5" y="17.0"/>
    <block type="ore" x="15.5" y="15.6"/>
    <block type="ore" x="16.4" y="15.8"/>
    <block type="ore" x="15.8" y="16.6"/>
    <block type="ore" x="16.6" y="16.7"/>
  </blocks>
  <searchArea x="1" y="4.5" width="18" height="14.5"/>
  <nest x="3.4" y="2.5" directionX="1" directionY="0" normalX="0" normalY="1"
        cellSize="1.2" cells="12"/>
</environment>
