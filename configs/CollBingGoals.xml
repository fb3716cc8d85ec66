<?xml version="1.0" encoding="UTF-8"?>
<!-- GMoDS goal model of the object construction application (seed report 3.1.1).
     Format: docs/organization.md. Load-scenario is executed by every robot (not auctioned);
     its plan raises loadA(n) / loadB(n) / loadC(n) once per object of each type, creating one
     Find-object-X goal per object. Finders raise foundX(object, x, y); a B or C pushed next to
     the building raises adjacentX(object, x, y, cell). Parameter types are those the plans read
     (collbing validate --list); the loader checks them. A delivery plan that sees a block it
     believes placed lying out of every building cell (knocked out by a later dock) raises
     displacedX(object, x, y), declared on the root so that any plan may raise it; it creates a
     Replace-object-X goal, a new task that puts the block back (docs/application.md). -->
<goalModel name="Object construction" root="Construct-objects">
  <goal name="Construct-objects" type="and">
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
    <goal name="Load-scenario" auctioned="false">
      <trigger event="loadA" target="Find-object-A"><parameter name="n" type="integer"/></trigger>
      <trigger event="loadB" target="Find-object-B"><parameter name="n" type="integer"/></trigger>
      <trigger event="loadC" target="Find-object-C"><parameter name="n" type="integer"/></trigger>
      <precedes target="Construct-A-objects"/>
      <precedes target="Construct-B-objects"/>
      <precedes target="Construct-C-objects"/>
    </goal>

    <!-- Add-object-C is held back until the A layer is complete, not until the B layer is: its
         carriers fetch their C from the tower while the B's are docked and wait at the plans'
         gate (the plan docks it only once the building holds every A and B). -->
    <goal name="Construct-A-objects" type="and">
      <precedes target="Add-object-B"/>
      <precedes target="Add-object-C"/>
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
      <goal name="Find-object-C">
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

    <!-- Under the root, whose AND cannot be achieved while one is open: a layer's own subtree
         may be achieved already when its block is knocked out, and a goal made under an achieved
         parent is obviated. The plans' gate keeps the next layer waiting until it is back. -->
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
