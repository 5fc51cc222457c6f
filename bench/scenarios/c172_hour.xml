<?xml version="1.0"?>
<!-- The issue's one-hour benchmark flight (docs/performance.md): the Cessna 172P trimmed in level
     cruise at 100 KCAS, 3000 ft, leaned for best power, heading east from the default airfield's
     region over its terrain, then flown for an hour with the wings held level and the heading
     held on the rudder, the stick left where the trim put it (the fuel burns: the weight and the CG
     change, and the aircraft climbs slowly), a 10 Hz CSV. -->
<scenario name="C172 one-hour cruise, 100 KCAS, 3000 ft, 10 Hz output">
  <vehicle file="../../data/aircraft/c172/aircraft.xml"/>
  <earth model="wgs84_rotating"/>
  <environment>
    <terrain model="default_airfield"/>
  </environment>
  <trimmed_start>
    <latitude unit="deg">47</latitude>
    <longitude unit="deg">8</longitude>
    <altitude unit="ft">3000</altitude>
    <heading unit="deg">90</heading>
    <calibrated_airspeed unit="kt">100</calibrated_airspeed>
    <climb_rate unit="ft/min">0</climb_rate>
  </trimmed_start>
  <events>
    <event>
      <at_time unit="s">0</at_time>
      <hold kind="wings_level"/>
      <hold kind="heading"><target unit="deg">90</target></hold>
    </event>
  </events>
  <run>
    <duration unit="s">3600</duration>
    <step unit="s">0.005</step>
    <output_interval unit="s">0.1</output_interval>
  </run>
</scenario>
