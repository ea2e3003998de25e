<PlanTests><Roster File="r"/><Plans File="p"/>
<Test Name="n"><Setup Seed="99999999999999999999" MaxAsked="lots" Instantiation="Any"/>
<Advance Seconds="1e13"/><ExpectOffers Rap="a" Count="1" Min="2"/><ExpectOffers Rap="a"/>
<ExpectMessages Type="x" Min="5" Max="1"/><Progress Rap="a" Plan="P[]" Role="R" Fraction="2"/>
<Sense Rap="a" Class="C" Id="i"><Field Name="f" Value="yes" Type="bool"/></Sense></Test>
<Test Name="n"/><Test Name="m"><Partition Raps=" , "/><ExpectExactlyOne Plan="P[]" Roles="A"/></Test>
</PlanTests>
