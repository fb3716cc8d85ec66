<?xml version="1.0" encoding="UTF-8"?>
<!-- An arena Box2D's floats cannot hold: refused at load time, never handed to Box2D. -->
<environment name="huge">
  <arena width="1e308" height="1e308"/>
  <building x="7" y="17.5"/>
  <bTower x="12.5" y="17.5"/>
  <cTower x="4" y="17.5"/>
</environment>
