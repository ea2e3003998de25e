<Scenario>
  <City BlockPitch="400" MaxSide="10"/>
</Scenario>
