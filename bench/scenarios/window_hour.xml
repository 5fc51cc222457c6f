<?xml version="1.0"?>
<!-- The window's hour (scripts/window-memory.sh, docs/performance.md): the Cessna 172P trimmed in
     level cruise at 100 KCAS and 4000 ft, 10 km west of the default airfield, heading east, then
     left hands off for an hour. It crosses the airfield's terrain in the first ten minutes and
     turns slowly south beyond it (the spiral mode), about 150 km from where it started: the
     window draws an hour of flight with the FDM, the instruments, the plots and the recorder
     running. The window flies no scenario events; this file has none. -->
<scenario name="C172 one hour hands off, 100 KCAS, 4000 ft">
  <vehicle file="../../data/aircraft/c172/aircraft.xml"/>
  <earth model="wgs84_rotating"/>
  <environment>
    <terrain model="default_airfield"/>
  </environment>
  <trimmed_start>
    <latitude unit="deg">47</latitude>
    <longitude unit="deg">7.868</longitude>
    <altitude unit="ft">4000</altitude>
    <heading unit="deg">90</heading>
    <calibrated_airspeed unit="kt">100</calibrated_airspeed>
    <climb_rate unit="ft/min">0</climb_rate>
  </trimmed_start>
  <run>
    <duration unit="s">3600</duration>
    <step unit="s">0.005</step>
    <output_interval unit="s">60</output_interval>
  </run>
</scenario>
