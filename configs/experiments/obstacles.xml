<?xml version="1.0" encoding="UTF-8"?>
<!-- Scenarios no plan was tuned on (issue 13: the mission completes on every sound scenario):
     static obstacles on the floor (collbing scenario - -obstacles N: boxes of 1 to 2.5 m at
     random, 2 m clear of the walls, the structures and each other), every layout, team sizes
     between the swept ones, and two uneven teams with uneven block counts, robots and blocks
     placed at random by each run's seed; the three allocators, loss 0 and 0.5, 0 or 2 robots
     failing for good at a turn in 100..1500 (every agent type keeps a living robot):
     6 x 3 x 2 x 2 x 10 = 720 runs. Turn limits: each scenario's default; runs that cannot
     progress end early. Results: docs/experiments.md ("Obstacles and uneven teams"). Run, e.g.
       collbing batch configs/experiments/obstacles.xml - -seed-list 1,2,3 - -jobs 1 - -out results/obstacles.csv -->
<experiment name="obstacles">
  <scenario label="o06-row"><generate robots="6" obstacles="4" layout="row" placement="random"/></scenario>
  <scenario label="o12-middle"><generate robots="12" obstacles="8" layout="middle" placement="random"/></scenario>
  <scenario label="o18-scattered"><generate robots="18" obstacles="12" layout="scattered" placement="random"/></scenario>
  <scenario label="o24-row"><generate robots="24" obstacles="16" layout="row" placement="random"/></scenario>
  <scenario label="t1-3-3-middle"><generate team="1,3,3" blocks="6,2,2" obstacles="6" layout="middle" placement="random"/></scenario>
  <scenario label="t4-2-3-scattered"><generate team="4,2,3" blocks="2,5,3" obstacles="8" layout="scattered" placement="random"/></scenario>
  <allocators values="central demircf cbba"/>
  <loss values="0 0.5"/>
  <failures counts="0 2" from="100" to="1500"/>
  <seeds count="10"/>
</experiment>
