<?xml version="1.0" encoding="UTF-8"?>
<!-- Foraging, not tuned on: a 20 x 20 m arena, eight food and four ore items placed at random in
     the search area by each seed, one nest of twelve 1.2 m cells (one per item) by the south
     wall. With team12-agents.xml (twelve robots, four with a HeavyGripper). -->
<environment name="Foraging-big-scattered" seed="1">
  <arena width="20" height="20" wallThickness="0.5"/>
  <physics turnSeconds="0.1" stepsPerTurn="6" velocityIterations="8" positionIterations="3"/>
  <robots radius="0.25" maxSpeed="1.0"/>
  <blocks size="0.3" groundFriction="0.6">
    <random type="food" count="8"/>
    <random type="ore" count="4"/>
  </blocks>
  <searchArea x="1" y="4.5" width="18" height="14.5"/>
  <nest x="3.4" y="2.5" directionX="1" directionY="0" normalX="0" normalY="1"
        cellSize="1.2" cells="12"/>
</environment>
