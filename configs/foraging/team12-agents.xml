<?xml version="1.0" encoding="UTF-8"?>
<!-- Foraging team of twelve Collectors along the south wall of a 20 m arena: all have a Gripper
     (food), four (h1-h4) also a HeavyGripper (ore). -->
<agents>
  <timing auctionTimeout="25" bidTimeout="10" confirmTimeout="5" achievedTaskCycle="15"
          execMsgCycle="5" commsTimeout="10"/>
  <communication range="0" loss="0"/>
  <sensors sonarRays="16" sonarRange="3" blobFinderRange="3" prodReach="0.35"/>
  <agentType name="Collector" capabilities="Sonar BlobFinder CBMovement CBCommunication
                                            AgentStatus CBLocation Clock Gripper NestStatus"/>
  <agent name="f1" type="Collector" x="1.5" y="1.0" heading="1.5708"/>
  <agent name="f2" type="Collector" x="3.0" y="1.0" heading="1.5708"/>
  <agent name="f3" type="Collector" x="4.5" y="1.0" heading="1.5708"/>
  <agent name="f4" type="Collector" x="6.0" y="1.0" heading="1.5708"/>
  <agent name="f5" type="Collector" x="7.5" y="1.0" heading="1.5708"/>
  <agent name="f6" type="Collector" x="9.0" y="1.0" heading="1.5708"/>
  <agent name="f7" type="Collector" x="10.5" y="1.0" heading="1.5708"/>
  <agent name="f8" type="Collector" x="12.0" y="1.0" heading="1.5708"/>
  <agent name="h1" type="Collector" x="13.5" y="1.0" heading="1.5708">
    <capability name="HeavyGripper"/></agent>
  <agent name="h2" type="Collector" x="15.0" y="1.0" heading="1.5708">
    <capability name="HeavyGripper"/></agent>
  <agent name="h3" type="Collector" x="16.5" y="1.0" heading="1.5708">
    <capability name="HeavyGripper"/></agent>
  <agent name="h4" type="Collector" x="18.0" y="1.0" heading="1.5708">
    <capability name="HeavyGripper"/></agent>
</agents>
