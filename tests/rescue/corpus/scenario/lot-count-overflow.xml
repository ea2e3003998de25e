<Scenario>
  <City BlocksX="1000" BlocksY="1000" LotsX="100" LotsY="100"/>
</Scenario>
