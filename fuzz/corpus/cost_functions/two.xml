<cost-functions>
  <cost-function type="DistanceToObjectCost"><task name="Push-object-A"/><task name="Push-object-B"/></cost-function>
  <cost-function type="RandomCost"><task name="Find-object-A"/></cost-function>
</cost-functions>
