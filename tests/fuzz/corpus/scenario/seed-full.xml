<?xml version="1.0"?>
<scenario name="full">
  <description>every element</description>
  <vehicle file="/abs/aircraft.xml"/>
  <earth model="round_nonrotating"/>
  <environment>
    <isa_offset unit="degF">-18</isa_offset>
    <wind unit="kt">
      <layer>
        <altitude unit="ft">0</altitude>
        <velocity_ned>0 10 0</velocity_ned>
      </layer>
      <layer>
        <altitude unit="km">3</altitude>
        <velocity_ned unit="km/h">5 20 -1</velocity_ned>
      </layer>
    </wind>
  </environment>
  <initial_state unit="deg">
    <latitude>45.5</latitude>
    <longitude unit="rad">-1.2</longitude>
    <altitude unit="nmi">1</altitude>
    <airspeed unit="ft/s">200</airspeed>
    <alpha>5</alpha>
    <beta unit="rad">0.01</beta>
    <attitude>
      <roll>10</roll>
      <pitch>-5</pitch>
      <heading>270</heading>
    </attitude>
    <body_rates unit="rpm">1 0 0</body_rates>
  </initial_state>
  <run unit="s">
    <duration unit="min">1</duration>
    <step unit="ms">10</step>
    <output_interval>0.5</output_interval>
  </run>
</scenario>
