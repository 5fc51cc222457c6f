<?xml version="1.0"?>
<!-- The sphere of the NASA 6-DOF check cases 6 to 10 (C_D = 0.1).
     Source: NASA TM-2015-218675 (NESC-RP-12-00770), models cannonball_aero.dml / cannonball_inertia.dml:
     a 6-inch sphere of 1 slug with Ixx = Iyy = Izz = 3.6 slug ft^2. -->
<vehicle name="NASA check-case sphere">
  <mass_properties>
    <element name="sphere">
      <mass unit="slug">1.0</mass>
      <cm unit="ft">0 0 0</cm>
      <inertia unit="slug*ft2">
        <ixx>3.6</ixx>
        <iyy>3.6</iyy>
        <izz>3.6</izz>
      </inertia>
    </element>
    <element name="a">
      <mass>1e308</mass>
      <cm>0 0 0</cm>
    </element>
    <element name="b">
      <mass>1e308</mass>
      <cm>0 0 0</cm>
    </element>
  </mass_properties>
  <aerodynamics>
    <constant_coefficient_body>
      <reference_area unit="ft2">0.1963495</reference_area>
      <span unit="ft">1</span>
      <chord unit="ft">1</chord>
      <drag_coefficient>0.1</drag_coefficient>
    </constant_coefficient_body>
  </aerodynamics>
</vehicle>
