<agents>
  <timing auctionTimeout="25" bidTimeout="10" confirmTimeout="5" achievedTaskCycle="15" execMsgCycle="5" commsTimeout="10"/>
  <communication range="5" loss="0.5"/>
  <sensors sonarRays="360" sonarRange="100" blobFinderRange="3" blobFinderTolerance="0.3" prodReach="0.35" locationNoise="0.1" headingNoise="0.01"/>
  <agent name="a" type="ACAgent" x="2" y="1" heading="-3"><capability name="Sonar" score="0.5"/><capability name="BProd"/></agent>
  <agent name="b" type="BAgent" x="3" y="1"/>
</agents>
