// The foraging application's built-in configuration files (the defaults of `collbing run
// --app foraging`); the same texts are configs/foraging/*.xml for reading and editing.
#include "application.h"

namespace collbing::app::detail {

namespace {

constexpr std::string_view kEnvironment = R"xml(<?xml version="1.0" encoding="UTF-8"?>
<!-- Foraging: a 14 x 14 m arena, four food items scattered and three ore items in a cluster,
     one nest (a row of seven 1.2 m cells, one per item) by the south wall. Kinds: food, ore. -->
<environment name="Foraging" seed="1">
  <arena width="14" height="14" wallThickness="0.5"/>
  <physics turnSeconds="0.1" stepsPerTurn="6" velocityIterations="8" positionIterations="3"/>
  <robots radius="0.25" maxSpeed="1.0"/>
  <blocks size="0.3" groundFriction="0.6">
    <block type="food" x="3.0" y="7.0"/>
    <block type="food" x="10.5" y="5.5"/>
    <block type="food" x="6.0" y="11.5"/>
    <block type="food" x="11.5" y="10.5"/>
    <block type="ore" x="2.5" y="11.5"/>
    <block type="ore" x="3.2" y="12.0"/>
    <block type="ore" x="2.4" y="12.4"/>
  </blocks>
  <searchArea x="1" y="4" width="12" height="9.5"/>
  <nest x="3.5" y="2.5" directionX="1" directionY="0" normalX="0" normalY="1"
        cellSize="1.2" cells="7"/>
</environment>
)xml";

constexpr std::string_view kAgents = R"xml(<?xml version="1.0" encoding="UTF-8"?>
<!-- Foraging team: six Collectors along the south wall; all have a Gripper (food), two also a
     HeavyGripper (ore). -->
<agents>
  <timing auctionTimeout="25" bidTimeout="10" confirmTimeout="5" achievedTaskCycle="15"
          execMsgCycle="5" commsTimeout="10"/>
  <communication range="0" loss="0"/>
  <sensors sonarRays="16" sonarRange="3" blobFinderRange="3" prodReach="0.35"/>
  <agentType name="Collector" capabilities="Sonar BlobFinder CBMovement CBCommunication
                                            AgentStatus CBLocation Clock Gripper NestStatus"/>
  <agent name="f1" type="Collector" x="1.5" y="1.0" heading="1.5708"/>
  <agent name="f2" type="Collector" x="2.5" y="1.0" heading="1.5708"/>
  <agent name="f3" type="Collector" x="3.5" y="1.0" heading="1.5708"/>
  <agent name="f4" type="Collector" x="10.5" y="1.0" heading="1.5708"/>
  <agent name="h1" type="Collector" x="11.5" y="1.0" heading="1.5708">
    <capability name="HeavyGripper"/></agent>
  <agent name="h2" type="Collector" x="12.5" y="1.0" heading="1.5708">
    <capability name="HeavyGripper"/></agent>
</agents>
)xml";

constexpr std::string_view kCosts = R"xml(<?xml version="1.0" encoding="UTF-8"?>
<cost-functions>
  <cost-function type="DistanceViaNestCost">
    <task name="Carry-food"/>
    <task name="Carry-ore"/>
    <task name="Return-food"/>
  </cost-function>
  <cost-function type="RandomCost">
    <task name="Find-food"/>
    <task name="Find-ore"/>
  </cost-function>
</cost-functions>
)xml";

constexpr std::string_view kGoals = R"xml(<?xml version="1.0" encoding="UTF-8"?>
<!-- GMoDS goal model of foraging. Survey (every robot, not auctioned) raises loadFood(n) and
     loadOre(n) once per item, creating one Find goal per item; finders raise foundX(object, x,
     y), creating a Carry goal. Collect-food precedes Carry-ore: ore is carried only once all
     food is in the nest. A carrier that sees an item it believes delivered lying outside the nest
     raises an event that makes a new goal to carry it back: misplacedFood (Carry-food) while
     food is carried, misplacedOre (Carry-ore) or strayFood (Return-food, under Collect-ore:
     Collect-food is achieved by then) while ore is. -->
<goalModel name="Foraging" root="Forage">
  <goal name="Forage" type="and">
    <goal name="Survey" auctioned="false">
      <trigger event="loadFood" target="Find-food"><parameter name="n" type="integer"/></trigger>
      <trigger event="loadOre" target="Find-ore"><parameter name="n" type="integer"/></trigger>
      <precedes target="Collect-food"/>
      <precedes target="Collect-ore"/>
    </goal>
    <goal name="Collect-food" type="and">
      <precedes target="Carry-ore"/>
      <goal name="Find-food">
        <parameter name="n" type="integer"/>
        <trigger event="foundFood" target="Carry-food">
          <parameter name="object" type="integer"/>
          <parameter name="x" type="number"/><parameter name="y" type="number"/>
        </trigger>
      </goal>
      <goal name="Carry-food">
        <parameter name="object" type="integer"/>
        <parameter name="x" type="number"/><parameter name="y" type="number"/>
        <trigger event="misplacedFood" target="Carry-food">
          <parameter name="object" type="integer"/>
          <parameter name="x" type="number"/><parameter name="y" type="number"/>
        </trigger>
      </goal>
    </goal>
    <goal name="Collect-ore" type="and">
      <goal name="Find-ore">
        <parameter name="n" type="integer"/>
        <trigger event="foundOre" target="Carry-ore">
          <parameter name="object" type="integer"/>
          <parameter name="x" type="number"/><parameter name="y" type="number"/>
        </trigger>
      </goal>
      <goal name="Carry-ore">
        <parameter name="object" type="integer"/>
        <parameter name="x" type="number"/><parameter name="y" type="number"/>
        <trigger event="misplacedOre" target="Carry-ore">
          <parameter name="object" type="integer"/>
          <parameter name="x" type="number"/><parameter name="y" type="number"/>
        </trigger>
        <trigger event="strayFood" target="Return-food">
          <parameter name="object" type="integer"/>
          <parameter name="x" type="number"/><parameter name="y" type="number"/>
        </trigger>
      </goal>
      <goal name="Return-food">
        <parameter name="object" type="integer"/>
        <parameter name="x" type="number"/><parameter name="y" type="number"/>
        <trigger event="strayFood" target="Return-food">
          <parameter name="object" type="integer"/>
          <parameter name="x" type="number"/><parameter name="y" type="number"/>
        </trigger>
        <trigger event="misplacedOre" target="Carry-ore">
          <parameter name="object" type="integer"/>
          <parameter name="x" type="number"/><parameter name="y" type="number"/>
        </trigger>
      </goal>
    </goal>
  </goal>
</goalModel>
)xml";

constexpr std::string_view kRoles = R"xml(<?xml version="1.0" encoding="UTF-8"?>
<!-- OMACS role model of foraging: searchers find, carriers (Gripper) carry food, heavy
     carriers (HeavyGripper) carry ore. -->
<roleModel name="Foraging">
  <capability name="Sonar"/>
  <capability name="BlobFinder"/>
  <capability name="CBMovement"/>
  <capability name="CBCommunication"/>
  <capability name="CBLocation"/>
  <capability name="NestStatus"/>
  <capability name="Gripper"/>
  <capability name="HeavyGripper"/>

  <role name="Forager">
    <requires capability="Sonar"/>
    <requires capability="BlobFinder"/>
    <requires capability="CBMovement"/>
    <requires capability="CBCommunication"/>
    <requires capability="CBLocation"/>
    <requires capability="NestStatus"/>
    <achieves goal="Survey"/>
    <achieves goal="Find-food"/>
    <achieves goal="Find-ore"/>
  </role>
  <role name="Carrier" extends="Forager">
    <requires capability="Gripper"/>
    <achieves goal="Carry-food"/>
    <achieves goal="Return-food"/>
  </role>
  <role name="HeavyCarrier" extends="Forager">
    <requires capability="HeavyGripper"/>
    <achieves goal="Carry-ore"/>
  </role>

  <agent name="SearcherAgent">
    <possesses capability="Sonar"/>
    <possesses capability="BlobFinder"/>
    <possesses capability="CBMovement"/>
    <possesses capability="CBCommunication"/>
    <possesses capability="CBLocation"/>
  </agent>
</roleModel>
)xml";

}  // namespace

std::string_view foragingConfig(Application::ConfigFile file) {
  switch (file) {
    case Application::ConfigFile::kEnvironment:
      return kEnvironment;
    case Application::ConfigFile::kAgents:
      return kAgents;
    case Application::ConfigFile::kCosts:
      return kCosts;
    case Application::ConfigFile::kGoals:
      return kGoals;
    case Application::ConfigFile::kRoles:
      return kRoles;
  }
  return {};
}

}  // namespace collbing::app::detail
