<?xml version="1.0"?>
<!-- The Cessna 172P on a 3 deg final for runway 09 of the default airfield, 3 km before the
     threshold (east -3597.8 m, north +125.6 m of the field's reference point: 47.001130 N
     7.952696 E), 160 m above the field (580 m), 65 kt, wings level. -->
<scenario name="C172 on final for runway 09">
  <vehicle file="../aircraft/c172/aircraft.xml"/>
  <earth model="wgs84_rotating"/>
  <environment>
    <isa_offset unit="K">0</isa_offset>
  </environment>
  <initial_state>
    <latitude unit="deg">47.001130</latitude>
    <longitude unit="deg">7.952696</longitude>
    <altitude unit="m">580</altitude>
    <airspeed unit="kt">65</airspeed>
    <attitude unit="deg">
      <roll>0</roll>
      <pitch>0</pitch>
      <heading>92</heading>
    </attitude>
    <body_rates unit="deg/s">0 0 0</body_rates>
  </initial_state>
  <run>
    <duration unit="s">60</duration>
    <step unit="s">0.005</step>
    <output_interval unit="s">1</output_interval>
  </run>
</scenario>
