<?xml version="1.0" encoding="UTF-8"?>
<!-- The generated family with the structures elsewhere than along the north wall (issue 13:
     the mission completes on every sound scenario): layout "middle" (the building and both
     towers in one row across the arena's middle, open on both sides) and "scattered" (each
     structure somewhere of its own), teams of 6, 12, 30 and 60 robots (collbing scenario
     - -layout middle|scattered - -placement random - -seed S: the run's seed places robots and
     blocks), with the centralized baseline, DEMiR-CF and CBBA, message loss 0, no failures:
     2 x 4 x 3 x 10 = 240 runs. Turn limits: each scenario's default (collbing run - -help); runs
     that cannot progress end early. Results: docs/experiments.md ("Other layouts"). Run, e.g.
       collbing batch configs/experiments/layouts.xml - -allocator central - -jobs 1 - -out results/layouts.csv -->
<experiment name="layouts">
  <scenario label="m06"><generate robots="6" layout="middle" placement="random"/></scenario>
  <scenario label="m12"><generate robots="12" layout="middle" placement="random"/></scenario>
  <scenario label="m30"><generate robots="30" layout="middle" placement="random"/></scenario>
  <scenario label="m60"><generate robots="60" layout="middle" placement="random"/></scenario>
  <scenario label="s06"><generate robots="6" layout="scattered" placement="random"/></scenario>
  <scenario label="s12"><generate robots="12" layout="scattered" placement="random"/></scenario>
  <scenario label="s30"><generate robots="30" layout="scattered" placement="random"/></scenario>
  <scenario label="s60"><generate robots="60" layout="scattered" placement="random"/></scenario>
  <allocators values="central demircf cbba"/>
  <loss values="0"/>
  <failures counts="0"/>
  <seeds count="10"/>
</experiment>
