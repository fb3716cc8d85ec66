<?xml version="1.0" encoding="UTF-8"?>
<!-- Foraging, not tuned on: the built-in arena and nest (14 x 14 m, a row of seven 1.2 m cells
     by the south wall), but the four food and three ore items placed at random in the search
     area by each seed instead of the built-in places (ore no longer clustered). Run with the
     built-in team (configs/experiments/foraging-scenarios.xml). -->
<environment name="Foraging-scattered" seed="1">
  <arena width="14" height="14" wallThickness="0.5"/>
  <physics turnSeconds="0.1" stepsPerTurn="6" velocityIterations="8" positionIterations="3"/>
  <robots radius="0.25" maxSpeed="1.0"/>
  <blocks size="0.3" groundFriction="0.6">
    <random type="food" count="4"/>
    <random type="ore" count="3"/>
  </blocks>
  <searchArea x="1" y="4" width="12" height="9.5"/>
  <nest x="3.5" y="2.5" directionX="1" directionY="0" normalX="0" normalY="1"
        cellSize="1.2" cells="7"/>
</environment>
