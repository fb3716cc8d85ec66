<?xml version="1.0" encoding="UTF-8"?>
<!-- Which DEMiR-CF cost function each auctioned goal uses (seed report 3.2.4).
     Format: docs/configs.md. Names come from the cost-function registry (collbing validate
     --list lists them). Load-scenario is not auctioned and needs none. -->
<cost-functions>
  <cost-function type="DistanceToObjectCost">
    <task name="Push-object-A"/>
    <task name="Push-object-B"/>
    <task name="Add-object-B"/>
    <task name="Add-object-C"/>
    <task name="Replace-object-A"/>
    <task name="Replace-object-B"/>
    <task name="Replace-object-C"/>
  </cost-function>
  <!-- Push-object-C competes with Push-object-A for the ACProd robots: 30 m more, so that the
       A layer, which gates the layers above it, is done first. -->
  <cost-function type="UpperLayerDistanceCost">
    <task name="Push-object-C"/>
  </cost-function>
  <cost-function type="RandomCost">
    <task name="Find-object-A"/>
    <task name="Find-object-B"/>
    <task name="Find-object-C"/>
  </cost-function>
</cost-functions>
