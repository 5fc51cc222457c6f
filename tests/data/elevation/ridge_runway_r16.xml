<?xml version="1.0"?>
<!-- The C172 on runway 09 of the default airfield laid on a user's elevation model (ridge.r16,
     made by make_ridge.py): a valley at ~450 m with a ridge up to ~1700 m 6 km east, ahead. -->
<scenario name="C172 on runway 09 below a ridge (r16 elevation file)">
  <vehicle file="../../../data/aircraft/c172/aircraft.xml"/>
  <earth model="wgs84_rotating"/>
  <environment>
    <terrain model="default_airfield">
      <elevation file="ridge.r16" size="32 km" min="300 m" max="1800 m"/>
    </terrain>
  </environment>
  <ground_start>
    <runway end="09"/>
    <distance_from_threshold unit="m">10</distance_from_threshold>
  </ground_start>
  <run>
    <duration unit="s">2</duration>
    <step unit="s">0.002</step>
    <output_interval unit="s">1</output_interval>
  </run>
</scenario>
