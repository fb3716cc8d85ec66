<?xml version="1.0" encoding="UTF-8"?>
<!-- A sweep of 12 short runs (two loss rates x two failure settings x three seeds, 150 turns
     each) that finishes in about a second: for trying batch, merge and summarize, and for
     tests. The runs stop long before the tower is built. -->
<experiment name="smoke" maxTurns="150">
  <scenario label="default"/>
  <loss values="0 0.5"/>
  <failures counts="0 1" from="10" to="100"/>
  <seeds count="3"/>
</experiment>
