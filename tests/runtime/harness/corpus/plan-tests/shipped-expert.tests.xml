<?xml version="1.0" encoding="UTF-8"?>
<!-- The fire chief performs role-allocation roles himself: he assigns, holds, or drops. -->
<PlanTests>
  <Roster File="team-with-people.xml"/>
  <Plans File="people-plans.xml"/>

  <Test Name="the chief holds role-allocation roles until he acts, then assigns and drops">
    <Setup MaxAsked="0%"/>
    <Sense Rap="observer" Class="Fire" Id="b8">
      <Field Name="location" Value="b8"/><Field Name="extinguished" Value="false"/>
    </Sense>
    <Sense Rap="observer" Class="Fire" Id="b9">
      <Field Name="location" Value="b9"/><Field Name="extinguished" Value="false"/>
    </Sense>
    <Settle/>
    <ExpectAllocationRoles Rap="chief" Count="2"/>
    <Advance Seconds="600"/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b8]" Role="Primary" Rap=""/>
    <Assign Rap="chief" Plan="Fight Fire[location=b8]" Role="Primary" To="brigade-2"/>
    <Drop Rap="chief" Plan="Fight Fire[location=b9]" Role="Primary"/>
    <Settle/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b8]" Role="Primary" Rap="brigade-2"/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b9]" Role="Primary" Rap=""/>
    <ExpectAllocationRoles Rap="chief" Count="0"/>
    <ExpectMessages Type="role-assigned" From="chief" To="brigade-2" Count="1"/>
  </Test>
</PlanTests>
