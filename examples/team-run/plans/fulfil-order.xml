<?xml version="1.0" encoding="UTF-8"?>
<!-- An order is picked and packed, in that order; it is achieved when it has shipped. -->
<TeamPlanTemplate Name="Fulfil Order">
  <Team><Id Name="Warehouse"/></Team>
  <Precondition>
    <Key Name="order" Type="Input"/>
    <Key Name="shipped" Value="false"/>
  </Precondition>
  <Postcondition Type="achieved">
    <Key Name="shipped" Type="True"/>
  </Postcondition>
  <Role Name="Pick" Label="Pick"/>
  <Role Name="Pack" Label="Pack"/>
  <Constraint Type="Sequence" Roles="Pick Pack"/>
</TeamPlanTemplate>
