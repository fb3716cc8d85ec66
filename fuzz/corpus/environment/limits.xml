<environment seed="5">
  <arena width="1000" height="1000" wallThickness="100"/>
  <physics turnSeconds="10" stepsPerTurn="1000" gravity="100"/>
  <robots radius="0.02" maxSpeed="100" density="100000" friction="10"/>
  <blocks size="0.02" density="100000" groundFriction="10" friction="10">
    <block type="A" x="999.985" y="0.015" angle="1000"/>
    <random type="B" count="3"/>
  </blocks>
  <searchArea x="1" y="1" width="900" height="900"/>
  <building x="500" y="990" cellSize="10" cells="4" directionX="1" directionY="0" normalX="0" normalY="-1"/>
  <bTower x="0.01" y="999.99" cellSize="0.02"/>
  <cTower x="999.99" y="999.99" cellSize="0.02"/>
</environment>
