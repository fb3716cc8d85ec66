<cost-functions>
  <cost-function type="RandomCost"><task name="Find-object-A"/></cost-function>
  <cost-function type="TeleportCost"><task name="Push-object-A"/></cost-function>
</cost-functions>
