<?xml version="1.0" encoding="UTF-8"?>
<!-- The warehouse team of examples/adapter: every RAP is a warehouse.robot (warehouse_robot.cpp);
     the supervisor is the team's allocation expert. -->
<Roster>
  <Team Name="Warehouse" MaxAsked="100%" RecirculationDelay="1"/>
  <Rap Id="picker" Kind="robot" Adapter="warehouse.robot" Capacity="1">
    <Member Team="Warehouse"/>
    <Capability Name="Pick" Value="0.9"/>
    <Autonomy Policy="autonomous"/>
    <Parameter Name="work_seconds" Value="20"/>
  </Rap>
  <Rap Id="packer" Kind="robot" Adapter="warehouse.robot" Capacity="1">
    <Member Team="Warehouse"/>
    <Capability Name="Pack" Value="0.8"/>
    <Autonomy Policy="autonomous"/>
  </Rap>
  <!-- Perform="ask": the supervisor's adapter, not its proxy, performs the role-allocation
       roles it takes (Robot::expert). -->
  <Rap Id="supervisor" Kind="agent" Adapter="warehouse.robot" Capacity="1" AllocationExpert="true">
    <Member Team="Warehouse"/>
    <Autonomy Policy="autonomous" Perform="ask"/>
  </Rap>
</Roster>
