<?xml version="1.0" encoding="UTF-8"?>
<!-- What happens to the warehouse team (plans/schema/team-script.xsd): two orders arrive, the
     faster picker refuses work for a while, each pick and pack is finished, and the orders ship.
     Run it with rapteam run and the options roster, plans and script (README.md). -->
<TeamScript>
  <Setup Seed="7"/>
  <Rap Id="picker-1" Answers="reject"/>
  <Sense Rap="supervisor" Class="Order" Id="o1">
    <Field Name="order" Value="o1"/><Field Name="shipped" Value="false"/>
  </Sense>
  <Advance Seconds="5"/>
  <Rap Id="picker-1" Answers="accept"/>
  <Sense Rap="supervisor" Class="Order" Id="o2">
    <Field Name="order" Value="o2"/><Field Name="shipped" Value="false"/>
  </Sense>
  <Advance Seconds="5"/>
  <!-- picker-1 said no to o1, so picker-2 picks it; o2 went to picker-1. -->
  <Done Rap="picker-2" Plan="Fulfil Order[order=o1]" Role="Pick"/>
  <Advance Seconds="5"/>
  <Done Rap="packer" Plan="Fulfil Order[order=o1]" Role="Pack"/>
  <Sense Rap="packer" Class="Order" Id="o1">
    <Field Name="order" Value="o1"/><Field Name="shipped" Value="true"/>
  </Sense>
  <Advance Seconds="5"/>
</TeamScript>
