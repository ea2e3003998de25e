<?xml version="1.0" encoding="UTF-8"?>
<!-- The disaster-rescue team (seed 003, section 5), one RAP of every kind the shipped plans need,
     so that `rapteam validate plans/rescue/*.xml` checks every plan here against it: three
     fire-brigade agents (FightFire), a search robot (SearchBuilding, AssistRescue), a paramedic
     (TreatCivilian), the public voting on the city map (DeterminePriority; determine-priority.xml),
     a camera over the city and its director (WatchFire; watch-fire.xml), and the fire chief, a
     person who is the team's role-allocation expert. A rescue run generates its own roster of the
     same shape from the scenario (docs/rescue.md); this one is the example docs/roster.md explains. -->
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

  <Rap Id="robot-1" Kind="robot" Adapter="rescue.robot" Capacity="1">
    <Member Team="Response Team"/>
    <Capability Name="SearchBuilding" Value="1"/>
    <Capability Name="AssistRescue" Value="1"/>
    <Autonomy Policy="autonomous"/>
  </Rap>
  <Rap Id="paramedic-1" Kind="person" Adapter="rescue.paramedic" Capacity="1">
    <Member Team="Response Team"/>
    <Capability Name="TreatCivilian" Value="1"/>
    <Autonomy Policy="autonomous"/>
  </Rap>

  <Rap Id="crowd" Kind="person" Adapter="sdv.crowd" Capacity="4">
    <Member Team="Response Team"/>
    <Capability Name="DeterminePriority" Value="1"/>
    <Autonomy Policy="autonomous"/>
    <Parameter Name="crowd" Value="city"/>
    <Parameter Name="period" Value="30"/>
    <Parameter Name="belief" Value="PriorityDecision"/>
    <Parameter Name="choice-field" Value="fire"/>
  </Rap>

  <Rap Id="city-camera-director" Kind="agent" Adapter="camera.director" Capacity="100000">
    <Member Team="Response Team"/>
    <Capability Name="WatchFire" Value="1"/>
    <Parameter Name="camera" Value="city-camera"/>
    <Parameter Name="period" Value="10"/>
    <Parameter Name="request-width" Value="40"/>
    <Parameter Name="request-height" Value="30"/>
  </Rap>
  <Rap Id="city-camera" Kind="robot" Adapter="camera.ptz" Capacity="1">
    <Member Team="Response Team"/>
    <Parameter Name="w" Value="2500"/>
    <Parameter Name="h" Value="1000"/>
    <Parameter Name="zmin" Value="25"/>
    <Parameter Name="zmax" Value="100"/>
  </Rap>

  <Rap Id="fire-chief" Kind="person" Adapter="rescue.chief" Capacity="1" AllocationExpert="true">
    <Member Team="Response Team"/>
    <Autonomy Policy="ask-then-decide" Timeout="30"/>
    <Parameter Name="display" Value="console"/>
  </Rap>
</Roster>
