<?xml version="1.0" encoding="UTF-8"?>
<!-- The seed's design (seed-design.xml) for DEMiR-CF alone, with and without bounds on DPTSS's
     rough schedule (the agents file's <allocator name="demircf" scheduleTasks scheduleAgents>):
     the built-in default scenario, then the same team with scheduleTasks 1 and with
     scheduleAgents 1. 3 scenarios x 4 loss rates x 3 failure settings x 30 seeds = 1080 runs.
     Results: docs/performance.md, "Bounding DPTSS's rough schedule". Run:
       collbing batch configs/experiments/dptss-bounds.xml --out results/dptss-bounds.csv -->
<experiment name="dptss-bounds" maxTurns="20000">
  <scenario label="seed"/>
  <scenario label="tasks1" agents="dptss-tasks1-agents.xml"/>
  <scenario label="agents1" agents="dptss-agents1-agents.xml"/>
  <allocators values="demircf"/>
  <loss values="0 0.25 0.5 0.75"/>
  <failures counts="0 1 2" from="100" to="1500"/>
  <seeds count="30"/>
</experiment>
