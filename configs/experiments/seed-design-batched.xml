<?xml version="1.0" encoding="UTF-8"?>
<!-- The seed's design (seed-design.xml) with the bucket brigade batched: the default team with
     achievedRelay="batched" (batched-relay-agents.xml). Only DEMiR-CF relays achieved tasks, so
     the central and CBBA rows equal seed-design.xml's. 1080 runs. Results: docs/performance.md,
     "Batched achieved-task relay"; docs/experiments.md. Run:
       collbing batch configs/experiments/seed-design-batched.xml --out results/seed-design-batched.csv -->
<experiment name="seed-design-batched" maxTurns="20000">
  <scenario label="batched" agents="batched-relay-agents.xml"/>
  <allocators values="demircf central cbba"/>
  <loss values="0 0.25 0.5 0.75"/>
  <failures counts="0 1 2" from="100" to="1500"/>
  <seeds count="30"/>
</experiment>
