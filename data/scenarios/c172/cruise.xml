<?xml version="1.0"?>
<!-- The Cessna 172P trimmed in level cruise at 100 KCAS and 3000 ft over the equator, heading
     east, mixture leaned for best power, then flown hands off for two minutes: it should stay
     where it was trimmed (the slow phugoid and spiral modes are the only motion). -->
<scenario name="C172 hands-off cruise, 100 KCAS, 3000 ft">
  <vehicle file="../../aircraft/c172/aircraft.xml"/>
  <earth model="wgs84_rotating"/>
  <trimmed_start>
    <latitude unit="deg">0</latitude>
    <longitude unit="deg">0</longitude>
    <altitude unit="ft">3000</altitude>
    <heading unit="deg">90</heading>
    <calibrated_airspeed unit="kt">100</calibrated_airspeed>
    <climb_rate unit="ft/min">0</climb_rate>
  </trimmed_start>
  <run>
    <duration unit="s">120</duration>
    <step unit="s">0.005</step>
    <output_interval unit="s">1</output_interval>
  </run>
</scenario>
