<?xml version="1.0" encoding="UTF-8"?>
<!-- Algorithm 2: a person is asked, and the proxy takes control back when she does not answer. -->
<PlanTests>
  <Roster File="team-with-people.xml"/>
  <Plans File="people-plans.xml"/>

  <Test Name="a person is asked and accepts">
    <Sense Rap="observer" Class="Fire" Id="b3">
      <Field Name="location" Value="b3"/><Field Name="extinguished" Value="false"/>
    </Sense>
    <Settle/>
    <ExpectOffers Rap="alice" Count="1"/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b3]" Role="Primary" Rap="alice"/>
    <ExpectTold Rap="alice" Plan="Fight Fire[location=b3]" Role="Primary" Told="true"/>
  </Test>

  <Test Name="a person who rejects has the role passed on">
    <Rap Id="alice" Answers="reject"/>
    <Sense Rap="observer" Class="Fire" Id="b3">
      <Field Name="location" Value="b3"/><Field Name="extinguished" Value="false"/>
    </Sense>
    <Settle/>
    <ExpectOffers Rap="alice" Count="1"/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b3]" Role="Primary" Rap="brigade-1"/>
    <ExpectTold Rap="alice" Plan="Fight Fire[location=b3]" Role="Primary" Told="false"/>
  </Test>

  <Test Name="a person who rejects is not asked again while nothing changes, even as the role circulates">
    <Setup MaxAsked="infinite"/>
    <Rap Id="alice" Answers="reject"/>
    <Sense Rap="brigade-1" Class="Fire" Id="f1">
      <Field Name="location" Value="f1"/><Field Name="extinguished" Value="false"/>
    </Sense>
    <Sense Rap="brigade-2" Class="Fire" Id="f2">
      <Field Name="location" Value="f2"/><Field Name="extinguished" Value="false"/>
    </Sense>
    <Settle/>
    <Sense Rap="observer" Class="Fire" Id="b3">
      <Field Name="location" Value="b3"/><Field Name="extinguished" Value="false"/>
    </Sense>
    <Advance Seconds="70"/>
    <ExpectOffers Rap="alice" Count="1"/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b3]" Role="Primary" Rap=""/>
  </Test>

  <Test Name="a person who does not answer in time: her proxy decides for her">
    <Rap Id="alice" Answers="silent"/>
    <Sense Rap="observer" Class="Fire" Id="b3">
      <Field Name="location" Value="b3"/><Field Name="extinguished" Value="false"/>
    </Sense>
    <Advance Seconds="29"/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b3]" Role="Primary" Rap=""/>
    <Advance Seconds="2"/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b3]" Role="Primary" Rap="alice"/>
  </Test>

  <Test Name="a person who answers late is overruled by the timeout">
    <Rap Id="alice" Answers="reject" Delay="40"/>
    <Sense Rap="observer" Class="Fire" Id="b3">
      <Field Name="location" Value="b3"/><Field Name="extinguished" Value="false"/>
    </Sense>
    <Advance Seconds="60"/>
    <ExpectHolder Proxy="observer" Plan="Fight Fire[location=b3]" Role="Primary" Rap="alice"/>
  </Test>
</PlanTests>
