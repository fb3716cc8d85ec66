<?xml version="1.0" encoding="UTF-8"?>
<!-- The third variable of the seed's design: blocks placed at random by each seed
     (random-placement-environment.xml) and the robots' start poses permuted per seed, against
     message loss and failures, including one named schedule (a constructor fails and comes
     back), with DEMiR-CF, the centralized baseline and CBBA: 360 runs. Paths are relative to this
     file. -->
<experiment name="random-placement" maxTurns="20000">
  <scenario label="random" environment="random-placement-environment.xml" shuffleRobots="true"/>
  <allocators values="demircf central cbba"/>
  <loss values="0 0.25 0.5 0.75"/>
  <failures counts="0 1" from="100" to="1500"/>
  <schedule name="ac1-down-and-back">
    <fail robot="ac1" turn="400" recover="1200"/>
  </schedule>
  <seeds count="10"/>
</experiment>
