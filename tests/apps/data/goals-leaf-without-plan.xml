<?xml version="1.0" encoding="UTF-8"?>
<!-- The default goal model, except that Find-object-C is called Spot-object-C, which no plan achieves. -->
<goalModel name="Object construction" root="Construct-objects">
  <goal name="Construct-objects" type="and">
    <goal name="Load-scenario" auctioned="false">
      <trigger event="loadA" target="Find-object-A"><parameter name="n" type="integer"/></trigger>
      <trigger event="loadB" target="Find-object-B"><parameter name="n" type="integer"/></trigger>
      <trigger event="loadC" target="Spot-object-C"><parameter name="n" type="integer"/></trigger>
      <precedes target="Construct-A-objects"/>
      <precedes target="Construct-B-objects"/>
      <precedes target="Construct-C-objects"/>
    </goal>

    <goal name="Construct-A-objects" type="and">
      <precedes target="Add-object-B"/>
      <goal name="Find-object-A">
        <parameter name="n" type="integer"/>
        <trigger event="foundA" target="Push-object-A">
          <parameter name="object" type="integer"/>
          <parameter name="x" type="number"/><parameter name="y" type="number"/>
        </trigger>
      </goal>
      <goal name="Push-object-A">
        <parameter name="object" type="integer"/>
        <parameter name="x" type="number"/><parameter name="y" type="number"/>
      </goal>
    </goal>

    <goal name="Construct-B-objects" type="and">
      <precedes target="Add-object-C"/>
      <goal name="Find-object-B">
        <parameter name="n" type="integer"/>
        <trigger event="foundB" target="Push-object-B">
          <parameter name="object" type="integer"/>
          <parameter name="x" type="number"/><parameter name="y" type="number"/>
        </trigger>
      </goal>
      <goal name="Push-object-B">
        <parameter name="object" type="integer"/>
        <parameter name="x" type="number"/><parameter name="y" type="number"/>
        <trigger event="adjacentB" target="Add-object-B">
          <parameter name="object" type="integer"/>
          <parameter name="x" type="number"/><parameter name="y" type="number"/>
          <parameter name="cell" type="integer"/>
        </trigger>
      </goal>
      <goal name="Add-object-B">
        <parameter name="object" type="integer"/>
        <parameter name="x" type="number"/><parameter name="y" type="number"/>
        <parameter name="cell" type="integer"/>
      </goal>
    </goal>

    <goal name="Construct-C-objects" type="and">
      <goal name="Spot-object-C">
        <parameter name="n" type="integer"/>
        <trigger event="foundC" target="Push-object-C">
          <parameter name="object" type="integer"/>
          <parameter name="x" type="number"/><parameter name="y" type="number"/>
        </trigger>
      </goal>
      <goal name="Push-object-C">
        <parameter name="object" type="integer"/>
        <parameter name="x" type="number"/><parameter name="y" type="number"/>
        <trigger event="adjacentC" target="Add-object-C">
          <parameter name="object" type="integer"/>
          <parameter name="x" type="number"/><parameter name="y" type="number"/>
          <parameter name="cell" type="integer"/>
        </trigger>
      </goal>
      <goal name="Add-object-C">
        <parameter name="object" type="integer"/>
        <parameter name="x" type="number"/><parameter name="y" type="number"/>
        <parameter name="cell" type="integer"/>
      </goal>
    </goal>
    <!-- A placed block knocked out of its cell (as configs/CollBingGoals.xml). -->
    <trigger event="displacedA" target="Replace-object-A">
      <parameter name="object" type="integer"/>
      <parameter name="x" type="number"/><parameter name="y" type="number"/>
    </trigger>
    <trigger event="displacedB" target="Replace-object-B">
      <parameter name="object" type="integer"/>
      <parameter name="x" type="number"/><parameter name="y" type="number"/>
    </trigger>
    <trigger event="displacedC" target="Replace-object-C">
      <parameter name="object" type="integer"/>
      <parameter name="x" type="number"/><parameter name="y" type="number"/>
    </trigger>
    <goal name="Replace-object-A">
      <parameter name="object" type="integer"/>
      <parameter name="x" type="number"/><parameter name="y" type="number"/>
    </goal>
    <goal name="Replace-object-B">
      <parameter name="object" type="integer"/>
      <parameter name="x" type="number"/><parameter name="y" type="number"/>
    </goal>
    <goal name="Replace-object-C">
      <parameter name="object" type="integer"/>
      <parameter name="x" type="number"/><parameter name="y" type="number"/>
    </goal>
  </goal>
</goalModel>
