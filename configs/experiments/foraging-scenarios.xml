<?xml version="1.0" encoding="UTF-8"?>
<!-- Foraging on scenarios it was not tuned on (docs/foraging.md, "Other scenarios"): the
     built-in team with the seven items placed at random by each seed; twelve robots in a
     20 x 20 m arena with twelve items placed at random; the same with the items in two clusters
     far from the nest. Message loss 0, 0.5, 0.75 x 0, 1 or 2 robots failing (in turns 100..1500)
     x 20 seeds x DEMiR-CF, the centralized baseline and CBBA = 1620 runs. Run:
       collbing batch -app foraging configs/experiments/foraging-scenarios.xml -out FILE.csv
     (two dashes before app and out). -->
<experiment name="foraging-scenarios">
  <scenario label="scattered" environment="../foraging/scattered-environment.xml"/>
  <scenario label="big-scattered" environment="../foraging/big-scattered-environment.xml"
            agents="../foraging/team12-agents.xml"/>
  <scenario label="big-clusters" environment="../foraging/big-clusters-environment.xml"
            agents="../foraging/team12-agents.xml"/>
  <allocators values="demircf central cbba"/>
  <loss values="0 0.5 0.75"/>
  <failures counts="0 1 2" from="100" to="1500"/>
  <seeds count="20"/>
</experiment>
