<?xml version="1.0"?>
<!-- A normal take-off from runway 09 of the default airfield (elevation 420 m), as the handbook
     flies it: 2400 lb, flaps up, full rich. The engine is started on the parking brake; then
     brake off, full throttle, the runway heading held on the rudder and nose wheel, wings level,
     rotation at 55 KIAS (stick back), and once airborne the climb at 74 KIAS (V_Y). The CSV's
     on_ground column tells the lift-off: 66 KCAS after 443 m, where the handbook has about
     55 KIAS and 310 m at this elevation (docs/validation.md). -->
<scenario name="C172 take-off, runway 09, flaps up, 2400 lb">
  <vehicle file="../../aircraft/c172/aircraft.xml"/>
  <earth model="wgs84_rotating"/>
  <environment>
    <terrain model="default_airfield"/>
  </environment>
  <loading><total_mass unit="lb">2400</total_mass></loading>
  <ground_start>
    <runway end="09"/>
    <distance_from_threshold unit="m">10</distance_from_threshold>
  </ground_start>
  <events>
    <event>
      <at_time unit="s">0</at_time>
      <set control="mixture"><value>1</value></set>
      <set control="throttle"><value>0.1</value></set>
      <set control="starter"><value>1</value></set>
    </event>
    <event>
      <at_time unit="s">3</at_time>
      <set control="starter"><value>0</value></set>
    </event>
    <event>
      <at_time unit="s">5</at_time>
      <set control="parking_brake"><value>0</value></set>
      <set control="throttle"><value>1</value><ramp unit="s">3</ramp></set>
      <hold kind="heading"><target unit="deg">92</target></hold>
      <hold kind="wings_level"/>
    </event>
    <event>
      <when variable="calibrated_airspeed"><above unit="kt">55</above></when>
      <set control="pitch"><value>0.2</value><ramp unit="s">1</ramp></set>
    </event>
    <event>
      <when variable="on_ground"><below>0.5</below></when>
      <hold kind="airspeed"><target unit="kt">74</target></hold>
    </event>
  </events>
  <run>
    <duration unit="s">90</duration>
    <step unit="s">0.005</step>
    <output_interval unit="s">0.5</output_interval>
  </run>
</scenario>
