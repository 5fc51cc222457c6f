<?xml version="1.0"?>
<!-- NASA TM-2015-218675 (NESC-RP-12-00770) atmospheric check case 07: dropped sphere with drag in a steady wind.
     Initial conditions from the t = 0 row of the NESC reference trajectory. -->
<scenario name="NASA check case 07: dropped sphere with drag in a steady wind">
  <vehicle file="../../aircraft/nasa_sphere/aircraft.xml"/>
  <earth model="wgs84_rotating"/>
  <environment>
    <wind>
      <layer>
        <altitude unit="ft">0</altitude>
        <velocity_ned unit="ft/s">0 20 0</velocity_ned>
      </layer>
    </wind>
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
    <body_rates unit="deg/s">0 0 0</body_rates>
  </initial_state>
  <run unit="s"><duration>1</duration><step>0.01</step><output_interval>-0.01</output_interval></run>
</scenario>
