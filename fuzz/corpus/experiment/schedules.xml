<experiment name="schedules" maxTurns="500" range="4">
  <scenario label="default"/>
  <scenario label="shuffled" shuffleRobots="true" environment="env.xml" agents="/abs/agents.xml"/>
  <allocators values="demircf,central"/>
  <loss values="0,0.5"/>
  <failures counts="0 1" from="5" to="50"/>
  <schedule name="early"><fail robot="ac1" turn="10" recover="20"/><fail robot="b1" turn="3"/></schedule>
  <seeds values="4,9"/>
  <seeds count="3" first="7"/>
</experiment>
