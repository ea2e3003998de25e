<?xml version="1.0" encoding="UTF-8"?>
<!-- Two fire brigades and a fire chief, each a program of its own (brigade.py, chief.py, or the
     C++ brigade), each connecting to its proxy over the RAP protocol (interfaces/rap-protocol.md).
     Make the keys first and run the proxies as README.md here says. -->
<Roster>
  <Team Name="Response Team" MaxAsked="100%" MaxMetaLevel="2" RecirculationDelay="1"/>

  <Rap Id="brigade-1" Kind="agent" Capacity="1">
    <Member Team="Response Team"/>
    <Capability Name="FightFire" Value="0.9"/>
    <Autonomy Policy="ask-then-decide" Timeout="30"/>
    <RemoteRap Host="127.0.0.1" Port="7601" KeyFile="keys/brigade-1.key" Grace="30"/>
  </Rap>
  <Rap Id="brigade-2" Kind="agent" Capacity="1">
    <Member Team="Response Team"/>
    <Capability Name="FightFire" Value="0.8"/>
    <Autonomy Policy="ask-then-decide" Timeout="30"/>
    <RemoteRap Host="127.0.0.1" Port="7602" KeyFile="keys/brigade-2.key" Grace="30"/>
  </Rap>
  <Rap Id="fire-chief" Kind="person" Capacity="1" AllocationExpert="true">
    <Member Team="Response Team"/>
    <Autonomy Policy="ask" Perform="ask"/>
    <RemoteRap Host="127.0.0.1" Port="7603" KeyFile="keys/fire-chief.key" Grace="120"/>
  </Rap>
</Roster>
