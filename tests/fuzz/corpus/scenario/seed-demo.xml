<?xml version="1.0"?>
<!-- The headless demo flight: a 6-inch cannonball fired at 45 degrees and 600 kt from sea level
     at the equator, eastward, over the rotating WGS-84 Earth, until just before it lands. -->
<scenario name="Demo: cannonball shot eastward along the equator">
  <vehicle file="../aircraft/nasa_sphere/aircraft.xml"/>
  <earth model="wgs84_rotating"/>
  <environment>
    <isa_offset unit="K">0</isa_offset>
  </environment>
  <initial_state>
    <latitude unit="deg">0</latitude>
    <longitude unit="deg">0</longitude>
    <altitude unit="m">0</altitude>
    <airspeed unit="kt">600</airspeed>
    <attitude unit="deg">
      <roll>0</roll>
      <pitch>45</pitch>
      <heading>90</heading>
    </attitude>
    <body_rates unit="deg/s">0 0 0</body_rates>
  </initial_state>
  <run>
    <duration unit="s">36</duration>
    <step unit="s">0.01</step>
    <output_interval unit="s">1</output_interval>
  </run>
</scenario>
