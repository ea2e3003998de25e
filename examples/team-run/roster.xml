<?xml version="1.0" encoding="UTF-8"?>
<!-- A small warehouse team for `rapteam run` (a team of one's own): two picking robots whose
     proxies ask them before taking a role, a packer robot, and a supervisor (a person) who is the
     team's role-allocation expert. See docs/roster.md. -->
<Roster>
  <Team Name="Warehouse" MaxAsked="100%" RecirculationDelay="1"/>

  <Rap Id="picker-1" Kind="robot" Capacity="1">
    <Member Team="Warehouse"/>
    <Capability Name="Pick" Value="0.9"/>
    <Autonomy Policy="ask"/>
  </Rap>
  <Rap Id="picker-2" Kind="robot" Capacity="1">
    <Member Team="Warehouse"/>
    <Capability Name="Pick" Value="0.7"/>
    <Autonomy Policy="ask"/>
  </Rap>
  <Rap Id="packer" Kind="robot" Capacity="1">
    <Member Team="Warehouse"/>
    <Capability Name="Pack" Value="0.8"/>
    <Autonomy Policy="autonomous"/>
  </Rap>
  <Rap Id="supervisor" Kind="person" Capacity="1" AllocationExpert="true">
    <Member Team="Warehouse"/>
    <Autonomy Policy="ask-then-decide" Timeout="30"/>
  </Rap>
</Roster>
