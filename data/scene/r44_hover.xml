<?xml version="1.0"?>
<!-- The R44 at 2400 lb in a trimmed hover 15 m above the apron side of runway 09 of the default
     airfield (field elevation 420 m: 435 m), rotor at 102 % with the governor, heading 092 (down
     the runway), for screenshots of the rotorcraft over the scene (docs/scene.md). -->
<scenario name="R44 hover over the default airfield">
  <vehicle file="../aircraft/r44/aircraft.xml"/>
  <earth model="wgs84_rotating"/>
  <trimmed_start>
    <latitude unit="deg">47.0003</latitude>
    <longitude unit="deg">7.9985</longitude>
    <altitude unit="m">435</altitude>
    <heading unit="deg">92</heading>
    <airspeed unit="kt">0</airspeed>
    <climb_rate unit="ft/min">0</climb_rate>
  </trimmed_start>
  <run>
    <duration unit="s">5</duration>
    <step unit="s">0.005</step>
    <output_interval unit="s">0.1</output_interval>
  </run>
</scenario>
