<?xml version="1.0"?>
<vehicle name="full">
  <description>every element</description>
  <mass_properties unit="kg">
    <element name="body">
      <mass unit="lbm">10</mass>
      <cm unit="in">1 -2 0.5</cm>
      <inertia unit="kg*m2">
        <ixx>2</ixx>
        <iyy>3</iyy>
        <izz>4</izz>
        <ixy>0.1</ixy>
        <ixz unit="lbm*ft2">-0.2</ixz>
        <iyz>0.05</iyz>
      </inertia>
    </element>
    <element name="fuel">
      <mass>5</mass>
      <cm unit="m">0.1 0 0</cm>
    </element>
  </mass_properties>
  <aerodynamics>
    <constant_coefficient_body damping_rates="air">
      <reference_area unit="m2">1.5</reference_area>
      <span unit="m">2</span>
      <chord unit="cm">50</chord>
      <drag_coefficient unit="%">30</drag_coefficient>
      <roll_damping unit="1/deg">-0.01</roll_damping>
      <pitch_damping>-2</pitch_damping>
      <yaw_damping>-1</yaw_damping>
      <min_airspeed unit="kt">1</min_airspeed>
      <reference_point unit="mm">10 0 -5</reference_point>
    </constant_coefficient_body>
    <constant_coefficient_body damping_rates="inertial">
      <reference_area unit="in2">100</reference_area>
      <span>1</span>
      <chord>1</chord>
      <drag_coefficient>0</drag_coefficient>
    </constant_coefficient_body>
  </aerodynamics>
</vehicle>
