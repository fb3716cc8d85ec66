<?xml version="1.0" encoding="UTF-8"?>
<!-- GMoDS goal model of the object construction application (seed report 3.1.1).
     Format: docs/organization.md. Load-scenario is executed by every robot (not auctioned);
     its plan raises loadA(n) / loadB(n) / loadC(n) once per object of each type, creating one
     Find-object-X goal per object. Finders raise foundX(object, x, y); a B or C pushed next to
     the building raises adjacentX(object, x, y, cell). -->
<goalModel name="Object construction" root="Construct-objects">
  <goal name="Construct-objects" type="and">
    <goal name="Load-scenario" auctioned="false">
      <trigger event="loadA" target="Find-object-A"><parameter name="n"/></trigger>
      <trigger event="loadB" target="Find-object-B"><parameter name="n"/></trigger>
      <trigger event="loadC" target="Find-object-C"><parameter name="n"/></trigger>
      <precedes target="Construct-A-objects"/>
      <precedes target="Construct-B-objects"/>
      <precedes target="Construct-C-objects"/>
    </goal>

    <goal name="Construct-A-objects" type="and">
      <precedes target="Add-object-B"/>
      <goal name="Find-object-A">
        <parameter name="n"/>
        <trigger event="foundA" target="Push-object-A">
          <parameter name="object"/><parameter name="x"/><parameter name="y"/>
        </trigger>
      </goal>
      <goal name="Push-object-A">
        <parameter name="object"/><parameter name="x"/><parameter name="y"/>
      </goal>
    </goal>

    <goal name="Construct-B-objects" type="and">
      <precedes target="Add-object-C"/>
      <goal name="Find-object-B">
        <parameter name="n"/>
        <trigger event="foundB" target="Push-object-B">
          <parameter name="object"/><parameter name="x"/><parameter name="y"/>
        </trigger>
      </goal>
      <goal name="Push-object-B">
        <parameter name="object"/><parameter name="x"/><parameter name="y"/>
        <trigger event="adjacentB" target="Add-object-B">
          <parameter name="object"/><parameter name="x"/><parameter name="y"/>
          <parameter name="cell"/>
        </trigger>
      </goal>
      <goal name="Add-object-B">
        <parameter name="object"/><parameter name="x"/><parameter name="y"/>
        <parameter name="cell"/>
      </goal>
    </goal>

    <goal name="Construct-C-objects" type="and">
      <goal name="Find-object-C">
        <parameter name="n"/>
        <trigger event="foundC" target="Push-object-C">
          <parameter name="object"/><parameter name="x"/><parameter name="y"/>
        </trigger>
      </goal>
      <goal name="Push-object-C">
        <parameter name="object"/><parameter name="x"/><parameter name="y"/>
        <trigger event="adjacentC" target="Add-object-C">
          <parameter name="object"/><parameter name="x"/><parameter name="y"/>
          <parameter name="cell"/>
        </trigger>
      </goal>
      <goal name="Add-object-C">
        <parameter name="object"/><parameter name="x"/><parameter name="y"/>
        <parameter name="cell"/>
      </goal>
    </goal>
  </goal>
</goalModel>
