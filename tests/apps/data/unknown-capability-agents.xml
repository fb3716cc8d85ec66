<?xml version="1.0" encoding="UTF-8"?>
<!-- The default team with a Gripper (a foraging capability) on one robot: refused for the
     construction application, at the capability's line. -->
<agents>
  <agent name="searcher1" type="SearcherAgent" x="2.0" y="1.0" heading="1.5708"/>
  <agent name="ac1" type="ACAgent" x="5.0" y="1.0" heading="1.5708">
    <capability name="Gripper"/></agent>
  <agent name="b1" type="BAgent" x="8.0" y="1.0" heading="1.5708"/>
</agents>
