<Scenario>
  <City BlockPitch="400"/>
</Scenario>
