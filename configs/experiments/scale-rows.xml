<?xml version="1.0" encoding="UTF-8"?>
<!-- Time against travel (issue 13's 3x target): the generated family of scale.xml with the
     robots in rows along the south wall and the blocks above them (placement="rows", the
     default scenario's placement) instead of at random, the centralized baseline only, loss 0,
     no failures, 10 seeds: 40 runs, about a minute and a half on one core.
     Results: docs/experiments.md, "Time against travel". -->
<experiment name="scale-rows">
  <scenario label="r06rows"><generate robots="6" placement="rows"/></scenario>
  <scenario label="r12rows"><generate robots="12" placement="rows"/></scenario>
  <scenario label="r30rows"><generate robots="30" placement="rows"/></scenario>
  <scenario label="r60rows"><generate robots="60" placement="rows"/></scenario>
  <allocators values="central"/>
  <loss values="0"/>
  <failures counts="0"/>
  <seeds count="10"/>
</experiment>
