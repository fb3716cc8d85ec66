<?xml version="1.0" encoding="UTF-8"?>
<!-- Default object-construction scenario. Format: docs/configs.md. Units: m, s, rad, kg. -->
<environment name="CollBing" seed="1">
  <arena width="20" height="20" wallThickness="0.5"/>
  <physics turnSeconds="0.1" stepsPerTurn="6" velocityIterations="8" positionIterations="3"/>
  <robots radius="0.25" maxSpeed="1.0"/>
  <blocks size="0.4" groundFriction="0.6">
    <block type="A" x="3.0" y="6.0"/>
    <block type="A" x="10.0" y="9.0"/>
    <block type="A" x="16.5" y="13.0"/>
    <block type="B" x="6.0" y="12.5"/>
    <block type="B" x="15.0" y="5.0"/>
    <block type="C" x="8.5" y="4.0"/>
    <block type="C" x="13.0" y="10.5"/>
  </blocks>
  <searchArea x="1" y="2.5" width="18" height="12.5"/>
  <!-- Rows along the north side, delivered from the south (normal 0,-1); 2 m apart. -->
  <building x="7.0" y="17.5" directionX="1" directionY="0" normalX="0" normalY="-1"
            cellSize="0.5" cells="7"/>
  <bTower x="12.5" y="17.5" directionX="1" directionY="0" normalX="0" normalY="-1"
          cellSize="0.5" cells="2"/>
  <cTower x="4.0" y="17.5" directionX="1" directionY="0" normalX="0" normalY="-1"
          cellSize="0.5" cells="2"/>
</environment>
