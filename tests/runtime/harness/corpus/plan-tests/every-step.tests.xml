<PlanTests>
  <Roster File="team.xml"/>
  <Plans File="plans.xml"/>
  <Test Name="every step">
    <Setup MaxAsked="50%" Seed="3" Latency="0.02" Loss="0.1" Instantiation="SensedOnly"/>
    <Rap Id="alice" Answers="silent" Delay="2"/>
    <Sense Rap="observer" Class="Fire" Id="b3"><Field Name="location" Value="b3"/><Field Name="n" Value="3" Type="integer"/></Sense>
    <Advance Seconds="1.5"/>
    <Settle/>
    <Fail Rap="brigade-1" Reason="x"/>
    <FailProxy Proxy="brigade-2"/>
    <PeerStatus Proxy="brigade-2" Status="failed"/>
    <PeerStatus Proxy="brigade-2" Status="back" To="chief"/>
    <GiveUp Rap="a" Plan="P[k=v]" Role="R" Reason="y"/>
    <Done Rap="a" Plan="P[k=v]" Role="R"/>
    <Progress Rap="a" Plan="P[k=v]" Role="R" Fraction="0.25"/>
    <Assign Rap="chief" Plan="P[k=v]" Role="R" To="b"/>
    <Drop Rap="chief" Plan="P[k=v]" Role="R"/>
    <Answer Rap="alice" Accept="false"/>
    <Decide Rap="chief" Plan="P[k=v]" End="continue"/>
    <ReportCapability Rap="a" Capability="FightFire" Value="0.5"/>
    <ReportState Rap="a"><Field Name="water" Value="0.5" Type="real"/></ReportState>
    <Link From="a" To="b" Latency="0.5" Loss="1" Both="true"/>
    <Partition Raps="a, b c"/>
    <Heal/>
    <ExpectPlan Proxy="a" Plan="P[k=v]" State="ended"/>
    <ExpectPlans Template="P" Active="0"/>
    <ExpectHolder Proxy="a" Plan="P[k=v]" Role="R" Rap=""/>
    <ExpectHolders Plan="P[k=v]" Role="R" Count="1"/>
    <ExpectExactlyOne Plan="P[k=v]" Roles="R S"/>
    <ExpectOrder From="a" To="b"><Message Type="plan-established"/><Message Type="allocation-pass"/></ExpectOrder>
    <ExpectMessages Type="allocation-pass" From="a" Min="1" Max="2"/>
    <ExpectOffers Rap="a" Plan="P[k=v]" Role="R" Kind="allocation" Withdrawn="true" Max="3"/>
    <ExpectTold Rap="a" Plan="P[k=v]" Role="R" Told="true"/>
    <ExpectAllocationRoles Rap="chief" Min="0"/>
  </Test>
</PlanTests>
