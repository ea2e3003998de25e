<?xml version="1.0" encoding="UTF-8"?>
<!-- Algorithm 3: maxAsked, select, escalation to the fire chief, and reallocation. -->
<PlanTests>
  <Roster File="team.xml"/>
  <Plans File="../fight-fire.xml"/>

  <Test Name="the most capable brigades are asked first">
    <Sense Rap="observer" Class="Fire" Id="b3">
      <Field Name="location" Value="b3"/><Field Name="extinguished" Value="false"/>
    </Sense>
    <Settle/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b3]" Role="Primary" Rap="brigade-1"/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b3]" Role="Secondary" Rap="brigade-2"/>
    <ExpectMessages Type="allocation-pass" Count="2"/>
  </Test>

  <Test Name="maxAsked 0% escalates to the chief without offering the role to peers">
    <Setup MaxAsked="0%"/>
    <Sense Rap="brigade-1" Class="Fire" Id="b3">
      <Field Name="location" Value="b3"/><Field Name="extinguished" Value="false"/>
    </Sense>
    <Settle/>
    <!-- brigade-1 took Primary; it cannot take Secondary too, so the chief allocates it. -->
    <ExpectMessages Type="allocation-pass" From="brigade-1" To="chief" Count="1"/>
    <ExpectMessages Type="allocation-pass" Count="1"/>
    <ExpectMessages Type="role-assigned" From="chief" To="brigade-2" Count="1"/>
    <ExpectHolder Proxy="brigade-1" Plan="Fight Fire[location=b3]" Role="Secondary" Rap="brigade-2"/>
  </Test>

  <Test Name="maxAsked 100% asks every capable brigade once, then the chief holds the role until one is free">
    <Sense Rap="brigade-1" Class="Fire" Id="f1">
      <Field Name="location" Value="f1"/><Field Name="extinguished" Value="false"/>
    </Sense>
    <Sense Rap="brigade-3" Class="Fire" Id="f2">
      <Field Name="location" Value="f2"/><Field Name="extinguished" Value="false"/>
    </Sense>
    <Settle/>
    <ExpectHolders Plan="Fight Fire[location=f1]" Role="Secondary" Count="1"/>
    <ExpectHolders Plan="Fight Fire[location=f2]" Role="Secondary" Count="1"/>
    <Sense Rap="observer" Class="Fire" Id="f9">
      <Field Name="location" Value="f9"/><Field Name="extinguished" Value="false"/>
    </Sense>
    <Settle/>
    <!-- Two roles, each offered to the four brigades in turn, then escalated: they travel
         together, so one pass to the chief carries both (docs/communication.md). -->
    <ExpectMessages Type="allocation-pass" To="chief" Count="1"/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=f9]" Role="Primary" Rap=""/>
    <Sense Rap="brigade-2" Class="Fire" Id="f1">
      <Field Name="location" Value="f1"/><Field Name="extinguished" Value="true"/>
    </Sense>
    <Settle/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=f9]" Role="Primary" Rap="brigade-1"/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=f9]" Role="Secondary" Rap="brigade-2"/>
  </Test>

  <Test Name="maxAsked infinite never escalates and keeps the role circulating">
    <Setup MaxAsked="infinite"/>
    <Sense Rap="brigade-1" Class="Fire" Id="f1">
      <Field Name="location" Value="f1"/><Field Name="extinguished" Value="false"/>
    </Sense>
    <Sense Rap="brigade-3" Class="Fire" Id="f2">
      <Field Name="location" Value="f2"/><Field Name="extinguished" Value="false"/>
    </Sense>
    <Settle/>
    <Sense Rap="observer" Class="Fire" Id="f9">
      <Field Name="location" Value="f9"/><Field Name="extinguished" Value="false"/>
    </Sense>
    <Advance Seconds="10"/>
    <ExpectMessages Type="allocation-pass" To="chief" Count="0"/>
    <ExpectMessages Type="allocation-pass" To="brigade-4" Min="4"/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=f9]" Role="Primary" Rap=""/>
  </Test>

  <Test Name="a failed brigade's role is reallocated">
    <Sense Rap="observer" Class="Fire" Id="b3">
      <Field Name="location" Value="b3"/><Field Name="extinguished" Value="false"/>
    </Sense>
    <Settle/>
    <Fail Rap="brigade-1" Reason="engine fire"/>
    <Settle/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b3]" Role="Primary" Rap="brigade-3"/>
    <ExpectHolders Plan="Fight Fire[location=b3]" Role="Primary" Count="1"/>
  </Test>

  <Test Name="a role given up later goes back to allocation">
    <Sense Rap="observer" Class="Fire" Id="b3">
      <Field Name="location" Value="b3"/><Field Name="extinguished" Value="false"/>
    </Sense>
    <Settle/>
    <GiveUp Rap="brigade-2" Plan="Fight Fire[location=b3]" Role="Secondary"/>
    <Settle/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b3]" Role="Secondary" Rap="brigade-3"/>
  </Test>
</PlanTests>
