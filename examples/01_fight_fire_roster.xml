<?xml version="1.0" encoding="UTF-8"?>
<!-- The smallest rescue team, for examples/01_fight_fire.cpp (seed 003, section 5): three
     fire-brigade agents and the fire chief, a person who is the team's role-allocation expert.
     The whole rescue team, for every shipped plan, is plans/rescue/roster.xml (docs/roster.md). -->
<Roster>
  <Team Name="Response Team" MaxAsked="100%" MaxMetaLevel="2" RecirculationDelay="1">
    <Communication CostOfMessage="1" CostOfMiscoordination="20" PUnknown="1"/>
  </Team>

  <Rap Id="brigade-1" Kind="agent" Adapter="rescue.brigade" Capacity="1">
    <Member Team="Response Team"/>
    <Capability Name="FightFire" Value="0.9"/>
    <Autonomy Policy="autonomous"/>
  </Rap>
  <Rap Id="brigade-2" Kind="agent" Adapter="rescue.brigade" Capacity="1">
    <Member Team="Response Team"/>
    <Capability Name="FightFire" Value="0.8"/>
    <Autonomy Policy="autonomous"/>
  </Rap>
  <Rap Id="brigade-3" Kind="agent" Adapter="rescue.brigade" Capacity="1">
    <Member Team="Response Team"/>
    <Capability Name="FightFire" Value="0.6"/>
    <Autonomy Policy="autonomous"/>
  </Rap>

  <Rap Id="fire-chief" Kind="person" Adapter="rescue.chief" Capacity="1" AllocationExpert="true">
    <Member Team="Response Team"/>
    <Autonomy Policy="ask-then-decide" Timeout="30"/>
    <Parameter Name="display" Value="console"/>
  </Rap>
</Roster>
