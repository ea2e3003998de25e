<Scenario>
  <Units ExtinguishRange="1e3" BrigadeSpeed="2.5E+1"/>
</Scenario>
