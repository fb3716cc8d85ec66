<?xml version="1.0" encoding="UTF-8"?>
<!-- The default team (configs/CollBing-Agents.xml) with the bucket brigade batched
     (achievedRelay="batched": one AchievedTask message a cycle listing every achieved task):
     seed-design-batched.xml, docs/performance.md, "Batched achieved-task relay". -->
<agents>
  <timing auctionTimeout="25" bidTimeout="10" confirmTimeout="5" achievedTaskCycle="15"
          execMsgCycle="5" commsTimeout="10" achievedRelay="batched"/>
  <communication range="0" loss="0"/>
  <sensors sonarRays="16" sonarRange="3" blobFinderRange="3" prodReach="0.35"/>
  <agent name="searcher1" type="SearcherAgent" x="2.0" y="1.0" heading="1.5708"/>
  <agent name="searcher2" type="SearcherAgent" x="3.5" y="1.0" heading="1.5708"/>
  <agent name="ac1" type="ACAgent" x="5.0" y="1.0" heading="1.5708"/>
  <agent name="ac2" type="ACAgent" x="6.5" y="1.0" heading="1.5708"/>
  <agent name="b1" type="BAgent" x="8.0" y="1.0" heading="1.5708"/>
  <agent name="b2" type="BAgent" x="9.5" y="1.0" heading="1.5708"/>
</agents>
