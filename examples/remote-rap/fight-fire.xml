<?xml version="1.0" encoding="UTF-8"?>
<!-- The plan of the remote-RAP examples and of interfaces/rap-protocol.md's example exchange: a
     fire not yet extinguished starts "Fight Fire", whose one role needs FightFire; the plan is
     achieved once the fire is out. -->
<TeamPlanTemplate Name="Fight Fire">
  <Team><Id Name="Response Team"></Id></Team>
  <Precondition>
    <Key Name="location" Type="Input"></Key>
    <Key Name="extinguished" Value="False"></Key>
  </Precondition>
  <Postcondition Type="achieved">
    <Key Name="extinguished" Type="True"></Key>
  </Postcondition>
  <Role Name="FightFire" Label="Primary"></Role>
</TeamPlanTemplate>
