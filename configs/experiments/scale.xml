<?xml version="1.0" encoding="UTF-8"?>
<!-- The completion sweep of the generated family (issue 13): teams of 6, 12, 30 and 60 robots
     (2s of each type, 3s A + 2s B + 2s C blocks, 400s m2, structures in a row along the north
     wall), robots and blocks placed at random by each seed (collbing scenario - -placement
     random - -seed S), with DEMiR-CF and the centralized baseline, message loss 0, 0.5 and
     0.75, and 0 or 2 robots failing for good at a turn in 100..1500 (chosen per seed so that
     every agent type keeps a living robot): 4 x 10 x 2 x 3 x 2 = 480 runs. Turn limits: each
     scenario's default (collbing run - -help); runs that cannot progress end early.
     Run: tools/run-scale-sweep.sh. Results: docs/experiments.md. -->
<experiment name="scale">
  <scenario label="r06"><generate robots="6" placement="random"/></scenario>
  <scenario label="r12"><generate robots="12" placement="random"/></scenario>
  <scenario label="r30"><generate robots="30" placement="random"/></scenario>
  <scenario label="r60"><generate robots="60" placement="random"/></scenario>
  <allocators values="demircf central"/>
  <loss values="0 0.5 0.75"/>
  <failures counts="0 2" from="100" to="1500"/>
  <seeds count="10"/>
</experiment>
