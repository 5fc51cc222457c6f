<?xml version="1.0"?>
<!-- The brick of NASA 6-DOF check case 3: no drag, C_lp = C_mq = C_nr = -1 per rad.
     Source: NASA TM-2015-218675 (NESC-RP-12-00770), models brick_aero.dml / brick_inertia.dml:
     an 8 x 4 x 2.25 in brick of 5 lbm (0.155404754 slug). -->
<vehicle name="NASA check-case damped brick">
  <mass_properties>
    <element name="brick">
      <mass unit="slug">0.155404754</mass>
      <cm unit="ft">0 0 0</cm>
      <inertia unit="slug*ft2">
        <ixx>0.00189422</ixx>
        <iyy>0.006211019</iyy>
        <izz>0.007194665</izz>
      </inertia>
    </element>
  </mass_properties>
  <aerodynamics>
    <!-- brick_aero.dml takes bodyAngularRate (AIAA S-119: relative to inertial space). -->
    <constant_coefficient_body damping_rates="inertial">
      <reference_area unit="ft2">0.22222</reference_area>
      <span unit="ft">0.33333</span>
      <chord unit="ft">0.66667</chord>
      <drag_coefficient>0</drag_coefficient>
      <roll_damping unit="1/rad">-1</roll_damping>
      <pitch_damping unit="1/rad">-1</pitch_damping>
      <yaw_damping unit="1/rad">-1</yaw_damping>
      <min_airspeed unit="ft/s">0.5</min_airspeed>
    </constant_coefficient_body>
  </aerodynamics>
</vehicle>
