<!-- examples/sharecam: one shared pan-tilt-zoom camera over a construction site (seed 002's
     field deployments). The director picks a frame every second for everybody who asks; the
     camera takes a second of servo time per move; the site supervisor reports hazards, and the
     team wants each hazard in view while it lasts (sharecam.xml). -->
<Roster>
  <Team Name="Site Team"/>

  <Rap Id="director" Kind="agent" Adapter="camera.director" Capacity="1000">
    <Member Team="Site Team"/>
    <Capability Name="WatchHazard" Value="1"/>
    <Parameter Name="camera" Value="cam"/>
    <Parameter Name="period" Value="1"/>
    <Parameter Name="eps" Value="0.1"/>
    <Parameter Name="request-width" Value="60"/>
    <Parameter Name="request-height" Value="45"/>
    <Parameter Name="coverage-belief" Value="HazardInView"/>
  </Rap>

  <Rap Id="cam" Kind="robot" Adapter="camera.ptz">
    <Member Team="Site Team"/>
    <Capability Name="PointCamera" Value="1"/>
    <Parameter Name="w" Value="500"/>
    <Parameter Name="h" Value="500"/>
    <Parameter Name="zmin" Value="40"/>
    <Parameter Name="zmax" Value="80"/>
    <Parameter Name="servo" Value="1"/>
  </Rap>

  <!-- No adapter: nothing is attached for the supervisor, so his proxy decides alone. -->
  <Rap Id="supervisor" Kind="person">
    <Member Team="Site Team"/>
    <Capability Name="Inspect" Value="1"/>
  </Rap>
</Roster>
