<?xml version="1.0" encoding="UTF-8"?>
<!-- OMACS role model of the object construction application (seed report 3.1.2), with the
     seed's three agent types (3.1). Format: docs/organization.md. Roles inherit the
     requirements of the roles they extend, not their achieves. -->
<roleModel name="Object construction">
  <capability name="Sonar"/>
  <capability name="BlobFinder"/>
  <capability name="CBMovement"/>
  <capability name="CBCommunication"/>
  <capability name="AgentStatus"/>
  <capability name="CBLocation"/>
  <capability name="BuildingStatus"/>
  <capability name="ObjectBTowerStatus"/>
  <capability name="ObjectCTowerStatus"/>
  <capability name="Clock"/>
  <capability name="ACProd"/>
  <capability name="BProd"/>

  <role name="BaseRole">
    <requires capability="Sonar"/>
    <requires capability="BlobFinder"/>
    <requires capability="CBMovement"/>
    <requires capability="CBCommunication"/>
    <requires capability="AgentStatus"/>
    <requires capability="CBLocation"/>
    <requires capability="BuildingStatus"/>
    <requires capability="ObjectBTowerStatus"/>
    <requires capability="ObjectCTowerStatus"/>
    <requires capability="Clock"/>
    <achieves goal="Load-scenario"/>
  </role>
  <role name="Scanner" extends="BaseRole">
    <achieves goal="Find-object-A"/>
    <achieves goal="Find-object-B"/>
    <achieves goal="Find-object-C"/>
  </role>
  <role name="ConstructorObjectA" extends="BaseRole">
    <requires capability="ACProd"/>
    <achieves goal="Find-object-A"/>
    <achieves goal="Push-object-A"/>
    <achieves goal="Replace-object-A"/>
  </role>
  <role name="ConstructorObjectB" extends="BaseRole">
    <requires capability="BProd"/>
    <achieves goal="Find-object-B"/>
    <achieves goal="Push-object-B"/>
    <achieves goal="Add-object-B"/>
    <achieves goal="Replace-object-B"/>
  </role>
  <role name="ConstructorObjectC" extends="BaseRole">
    <requires capability="ACProd"/>
    <achieves goal="Find-object-C"/>
    <achieves goal="Push-object-C"/>
    <achieves goal="Add-object-C"/>
    <achieves goal="Replace-object-C"/>
  </role>

  <agent name="SearcherAgent">
    <possesses capability="Sonar"/>
    <possesses capability="BlobFinder"/>
    <possesses capability="CBMovement"/>
    <possesses capability="CBCommunication"/>
    <possesses capability="AgentStatus"/>
    <possesses capability="CBLocation"/>
    <possesses capability="BuildingStatus"/>
    <possesses capability="ObjectBTowerStatus"/>
    <possesses capability="ObjectCTowerStatus"/>
    <possesses capability="Clock"/>
  </agent>
  <agent name="ACAgent" extends="SearcherAgent">
    <possesses capability="ACProd"/>
  </agent>
  <agent name="BAgent" extends="SearcherAgent">
    <possesses capability="BProd"/>
  </agent>
</roleModel>
