<?xml version="1.0" encoding="UTF-8"?>
<!-- The default arena and structures with the seven blocks (three A, two B, two C) placed at
     random in the search area by the run's seed (collbing batch passes each seed). Format:
     docs/configs.md. -->
<environment name="CollBing-random" seed="1">
  <arena width="20" height="20" wallThickness="0.5"/>
  <physics turnSeconds="0.1" stepsPerTurn="6" velocityIterations="8" positionIterations="3"/>
  <robots radius="0.25" maxSpeed="1.0"/>
  <blocks size="0.4" groundFriction="0.6">
    <random type="A" count="3"/>
    <random type="B" count="2"/>
    <random type="C" count="2"/>
  </blocks>
  <searchArea x="1" y="2.5" width="18" height="12.5"/>
  <building x="7.0" y="17.5" directionX="1" directionY="0" normalX="0" normalY="-1"
            cellSize="0.5" cells="7"/>
  <bTower x="12.5" y="17.5" directionX="1" directionY="0" normalX="0" normalY="-1"
          cellSize="0.5" cells="2"/>
  <cTower x="4.0" y="17.5" directionX="1" directionY="0" normalX="0" normalY="-1"
          cellSize="0.5" cells="2"/>
</environment>
