<?xml version="1.0"?>
<!-- A short-field take-off from runway 09 of the default airfield (elevation 420 m = 1378 ft), as
     the handbook flies it (C172P POH sections 4 and 5): 2400 lb, flaps 10, full rich, full
     throttle on the brakes, then brakes off, the runway heading held on the rudder and nose wheel,
     wings level, the nose raised from 48 KCAS to lift off near 51 KIAS, the climb at 59 KIAS
     (the handbook's speed at 50 ft is 56 KIAS) from 50 ft V_Y, 74 KIAS, and from 200 ft flaps up. The CSV's
     on_ground column tells the lift-off (docs/validation.md gives the figures). -->
<scenario name="C172 short-field take-off, runway 09, flaps 10, 2400 lb">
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
      <set control="throttle"><value>1</value><ramp unit="s">2</ramp></set>
      <set control="flaps"><value>0.3333</value></set>  <!-- 10 deg -->
      <hold kind="heading"><target unit="deg">92</target></hold>
      <hold kind="wings_level"/>
    </event>
    <event>
      <at_time unit="s">10</at_time>
      <set control="parking_brake"><value>0</value></set>
    </event>
    <event>
      <when variable="calibrated_airspeed"><above unit="kt">48</above></when>
      <set control="pitch"><value>0.6</value><ramp unit="s">1</ramp></set>
    </event>
    <event>
      <!-- 6 m above the field, clear of the ground: a momentary lift of the main wheels during the
           rotation must not start the climb hold, which would push the nose down on the runway -->
      <when variable="altitude"><above unit="m">426</above></when>
      <hold kind="airspeed"><target unit="kt">59</target></hold>
    </event>
    <event>
      <when variable="altitude"><above unit="m">436</above></when>  <!-- 50 ft: accelerate to V_Y -->
      <hold kind="airspeed"><target unit="kt">74</target><rate unit="kt/s">1</rate></hold>
    </event>
    <event>
      <when variable="altitude"><above unit="m">480</above></when>  <!-- 200 ft: flaps up -->
      <set control="flaps"><value>0</value></set>
    </event>
  </events>
  <run>
    <duration unit="s">90</duration>
    <step unit="s">0.005</step>
    <output_interval unit="s">0.5</output_interval>
  </run>
</scenario>
