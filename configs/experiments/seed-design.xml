<?xml version="1.0" encoding="UTF-8"?>
<!-- The experimental design of the seed's section 3.4.2 (after Sariel and Balch 2005) on the
     default scenario: message loss 0 to 0.75 in four steps x 0, 1 or 2 robots failing x 30
     seeds, each with DEMiR-CF, the centralized baseline and CBBA = 1080 runs. Failing robots are
     chosen per seed (every agent type keeps a living robot) and fail for good at a turn drawn in
     100..1500; the baseline gets the same failures for the same seed. Results:
     docs/experiments.md. Run:
       collbing batch configs/experiments/seed-design.xml --out results/seed-design.csv -->
<experiment name="seed-design" maxTurns="20000">
  <scenario label="default"/>
  <allocators values="demircf central cbba"/>
  <loss values="0 0.25 0.5 0.75"/>
  <failures counts="0 1 2" from="100" to="1500"/>
  <seeds count="30"/>
</experiment>
