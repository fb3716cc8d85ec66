<?xml version="1.0" encoding="UTF-8"?>
<!-- Default team: two searchers, two A/C constructors, two B constructors, starting along the
     south wall. Format: docs/configs.md. Timing values are in turns (0.1 s each). The three
     agent types are the seed's; an agents file of the construction application may name them
     without declaring them. -->
<agents>
  <timing auctionTimeout="25" bidTimeout="10" confirmTimeout="5" achievedTaskCycle="15"
          execMsgCycle="5" commsTimeout="10"/>
  <communication range="0" loss="0"/>
  <sensors sonarRays="16" sonarRange="3" blobFinderRange="3" prodReach="0.35"/>
  <agentType name="SearcherAgent"
             capabilities="Sonar BlobFinder CBMovement CBCommunication AgentStatus CBLocation
                           BuildingStatus ObjectBTowerStatus ObjectCTowerStatus Clock"/>
  <agentType name="ACAgent"
             capabilities="Sonar BlobFinder CBMovement CBCommunication AgentStatus CBLocation
                           BuildingStatus ObjectBTowerStatus ObjectCTowerStatus Clock ACProd"/>
  <agentType name="BAgent"
             capabilities="Sonar BlobFinder CBMovement CBCommunication AgentStatus CBLocation
                           BuildingStatus ObjectBTowerStatus ObjectCTowerStatus Clock BProd"/>
  <agent name="searcher1" type="SearcherAgent" x="2.0" y="1.0" heading="1.5708"/>
  <agent name="searcher2" type="SearcherAgent" x="3.5" y="1.0" heading="1.5708"/>
  <agent name="ac1" type="ACAgent" x="5.0" y="1.0" heading="1.5708"/>
  <agent name="ac2" type="ACAgent" x="6.5" y="1.0" heading="1.5708"/>
  <agent name="b1" type="BAgent" x="8.0" y="1.0" heading="1.5708"/>
  <agent name="b2" type="BAgent" x="9.5" y="1.0" heading="1.5708"/>
</agents>
