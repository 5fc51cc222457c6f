<?xml version="1.0"?>
<!-- A climb at V_Y as the handbook measures its rate of climb (C172P POH section 5: 2400 lb, full
     throttle, flaps up, 73 KIAS, 700 ft/min at sea level, ISA): trimmed in the climb at 200 ft,
     then flown for two minutes with the airspeed held on the elevator and the wings level, the
     throttle and mixture left full. The climb_mps column is the rate of climb. -->
<scenario name="C172 climb at 73 KCAS, full throttle, flaps up, 2400 lb">
  <vehicle file="../../aircraft/c172/aircraft.xml"/>
  <earth model="wgs84_rotating"/>
  <loading><total_mass unit="lb">2400</total_mass></loading>
  <trimmed_start>
    <latitude unit="deg">47</latitude>
    <longitude unit="deg">8</longitude>
    <altitude unit="ft">200</altitude>
    <heading unit="deg">90</heading>
    <calibrated_airspeed unit="kt">73</calibrated_airspeed>
    <throttle>1</throttle>
    <mixture>1</mixture>
  </trimmed_start>
  <events>
    <event>
      <at_time unit="s">0</at_time>
      <hold kind="wings_level"/>
      <hold kind="airspeed"><target unit="kt">73</target></hold>
    </event>
  </events>
  <run>
    <duration unit="s">120</duration>
    <step unit="s">0.005</step>
    <output_interval unit="s">1</output_interval>
  </run>
</scenario>
