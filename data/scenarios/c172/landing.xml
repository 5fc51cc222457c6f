<?xml version="1.0"?>
<!-- A normal landing on runway 09 of the default airfield (elevation 420 m = 1378 ft) and its
     ground roll, as the handbook flies it (C172P POH section 4: approach at 60-70 KIAS with flaps
     30, touchdown on the main wheels, then heavy braking): trimmed on a 3 deg approach at 60 KCAS
     with full flaps, 600 m before the threshold and 47 m above the field, aiming 300 m past it.
     At 8 m the throttle closes and the nose comes up to 7 deg for the flare; on the ground the nose is let
     down and the brakes are applied. The runway heading is held on the rudder all the way. -->
<scenario name="C172 landing, runway 09, flaps 30, 2400 lb">
  <vehicle file="../../aircraft/c172/aircraft.xml"/>
  <earth model="wgs84_rotating"/>
  <environment>
    <terrain model="default_airfield"/>
  </environment>
  <loading><total_mass unit="lb">2400</total_mass></loading>
  <trimmed_start>
    <!-- the runway's centre is at 47 N 8 E, its heading 092 and length 1200 m: 1200 m back along
         272 is 1199.3 m west and 41.9 m north of it -->
    <latitude unit="deg">47.000377</latitude>
    <longitude unit="deg">7.984200</longitude>
    <altitude unit="m">467</altitude>
    <heading unit="deg">92</heading>
    <calibrated_airspeed unit="kt">60</calibrated_airspeed>
    <climb_rate unit="ft/min">-320</climb_rate>  <!-- 3 deg at 60 kt -->
    <flaps>1</flaps>
    <mixture>1</mixture>
  </trimmed_start>
  <events>
    <event>
      <at_time unit="s">0</at_time>
      <hold kind="wings_level"/>
      <hold kind="heading"><target unit="deg">92</target></hold>
      <hold kind="airspeed"><target unit="kt">60</target></hold>
    </event>
    <event>
      <when variable="altitude"><below unit="m">428</below></when>
      <release kind="airspeed"/>
      <set control="throttle"><value>0</value><ramp unit="s">1</ramp></set>
      <hold kind="pitch_attitude"><target unit="deg">7</target></hold>
    </event>
    <event>
      <when variable="on_ground"><above>0.5</above></when>
      <release kind="pitch_attitude"/>
      <set control="pitch"><value>0</value><ramp unit="s">2</ramp></set>
      <set control="brakes"><value>0.9</value><ramp unit="s">1</ramp></set>
    </event>
  </events>
  <run>
    <duration unit="s">60</duration>
    <step unit="s">0.005</step>
    <output_interval unit="s">0.1</output_interval>
  </run>
</scenario>
