<?xml version="1.0" encoding="UTF-8"?>
<!-- Seed 003's experiment in the seed's regime (issue 11; docs/rescue.md, "The seed's experiment
     in the seed's regime"): a small, dense, mostly wooden city in which two predetermined fires
     (step 0) spread fast enough that brigades alone lose a large share of it in 100 steps;
     civilians trapped in damaged buildings; fixed starting positions for up to ten brigades.
     The default of `rapteam experiment`; run one configuration with
     rapteam run plans/rescue/scenarios/seed-regime.xml -->
<Scenario Name="seed regime" Seed="1" Steps="100">
  <City BlocksX="18" BlocksY="6" WoodShare="0.95" SteelShare="0" MinSide="15"
        DamagedShare="0.25" RefugeCount="2">
    <Building Block="2 1" Lot="1 0" Area="324" Floors="3" Material="wood"/>
    <Building Block="15 4" Lot="0 1" Area="324" Floors="3" Material="wood"/>
  </City>
  <Civilians Count="20"/>
  <Team Brigades="10" Robots="0" Paramedics="0">
    <Start Unit="brigade-1" At="9 3"/>
    <Start Unit="brigade-2" At="8 3"/>
    <Start Unit="brigade-3" At="10 3"/>
    <Start Unit="brigade-4" At="9 2"/>
    <Start Unit="brigade-5" At="9 4"/>
    <Start Unit="brigade-6" At="7 3"/>
    <Start Unit="brigade-7" At="11 3"/>
    <Start Unit="brigade-8" At="8 2"/>
    <Start Unit="brigade-9" At="10 4"/>
    <Start Unit="brigade-10" At="9 1"/>
  </Team>
  <Ignition Step="0" Block="2 1" Lot="1 0"/>
  <Ignition Step="0" Block="15 4" Lot="0 1"/>
</Scenario>
