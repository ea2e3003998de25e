<Scenario>
  <Coordination ResponseDelay="INF" RecirculationDelay="1e13"/>
</Scenario>
