<?xml version="1.0"?>
<!-- The Cessna 172P standing on the threshold of runway 09 of the default airfield ("Flightsim
     Field", fdm::default_heightfield(): 47.0 N 8.0 E, elevation 420 m, runway 09/27 on a true
     heading of 092 deg, 1200 x 30 m). The threshold of 09 is 600 m west of the field's reference
     point along the runway: east -599.6 m, north +20.9 m, i.e. 47.000188 N 7.992116 E Standing on
     its gear the reference CG is 1.33 m above the ground, pitched 0.037 rad (2.1 deg) nose up
     (the c172 file test). The aircraft is 10 m past the threshold on the centreline (east -589.6 m, north +20.6 m). -->
<scenario name="C172 on the threshold of runway 09">
  <vehicle file="../aircraft/c172/aircraft.xml"/>
  <earth model="wgs84_rotating"/>
  <environment>
    <isa_offset unit="K">0</isa_offset>
  </environment>
  <initial_state>
    <latitude unit="deg">47.000185</latitude>
    <longitude unit="deg">7.992248</longitude>
    <altitude unit="m">421.33</altitude>
    <velocity_ned unit="m/s">0 0 0</velocity_ned>
    <attitude unit="deg">
      <roll>0</roll>
      <pitch>2.12</pitch>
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
