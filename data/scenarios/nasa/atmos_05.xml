<?xml version="1.0"?>
<!-- NASA TM-2015-218675 (NESC-RP-12-00770) atmospheric check case 05: dropped tumbling sphere with drag over a rotating round Earth.
     Initial conditions from the t = 0 row of the NESC reference trajectory. -->
<scenario name="NASA check case 05: dropped tumbling sphere with drag over a rotating round Earth">
  <vehicle file="../../aircraft/nasa_sphere/aircraft.xml"/>
  <earth model="round_rotating"/>
  <environment>
    <isa_offset unit="K">0</isa_offset>
  </environment>
  <initial_state>
    <latitude unit="deg">0</latitude>
    <longitude unit="deg">0</longitude>
    <altitude unit="ft">30000</altitude>
    <velocity_ned unit="ft/s">0 0 0</velocity_ned>
    <attitude unit="deg">
      <roll>0</roll>
      <pitch>0</pitch>
      <heading>0</heading>
    </attitude>
    <body_rates unit="deg/s">10 20 30</body_rates>
  </initial_state>
  <run>
    <duration unit="s">30</duration>
    <step unit="s">0.01</step>
    <output_interval unit="s">0.1</output_interval>
  </run>
</scenario>
