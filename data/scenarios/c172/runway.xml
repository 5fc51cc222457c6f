<?xml version="1.0"?>
<!-- The Cessna 172P at rest on its gear on runway 09 of the default airfield, 10 m past the
     threshold, parking brake set, engine stopped: where a flight begins. -->
<scenario name="C172 on runway 09, ready for take-off">
  <vehicle file="../../aircraft/c172/aircraft.xml"/>
  <earth model="wgs84_rotating"/>
  <environment>
    <terrain model="default_airfield"/>
  </environment>
  <ground_start>
    <runway end="09"/>
    <distance_from_threshold unit="m">10</distance_from_threshold>
  </ground_start>
  <run>
    <duration unit="s">30</duration>
    <step unit="s">0.002</step>
    <output_interval unit="s">1</output_interval>
  </run>
</scenario>
