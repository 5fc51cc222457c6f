<?xml version="1.0"?>
<!-- The damped brick of NASA check case 3 dropped from 60000 ft and tumbling for 60 s: the
     workload of the real-time figures in docs/performance.md (flightsim run ... --realtime).
 -->
<scenario name="A 60 s flight of the damped NASA brick (real-time measurements)">
  <vehicle file="../aircraft/nasa_brick_damped/aircraft.xml"/>
  <earth model="wgs84_rotating"/>
  <environment>
    <isa_offset unit="K">0</isa_offset>
  </environment>
  <initial_state>
    <latitude unit="deg">0</latitude>
    <longitude unit="deg">0</longitude>
    <altitude unit="ft">60000</altitude>
    <velocity_ned unit="ft/s">0 0 0</velocity_ned>
    <attitude unit="deg">
      <roll>0</roll>
      <pitch>0</pitch>
      <heading>0</heading>
    </attitude>
    <body_rates unit="deg/s">10 20 30</body_rates>
  </initial_state>
  <run>
    <duration unit="s">60</duration>
    <step unit="s">0.01</step>
    <output_interval unit="s">0.1</output_interval>
  </run>
</scenario>
