<Scenario Steps="1000000000">
  <Civilians Count="1000000000"/>
  <Team Brigades="1000000000" Robots="1000000000" Paramedics="1000000000"/>
</Scenario>
