<?xml version="1.0"?>
<vehicle name="with limits">
  <mass_properties>
    <element name="body">
      <mass unit="kg">1000</mass>
      <cm unit="m">0 0 0</cm>
      <inertia unit="kg*m2"><ixx>1000</ixx><iyy>2000</iyy><izz>2500</izz><ixz>50</ixz></inertia>
    </element>
  </mass_properties>
  <limits>
    <max_load_factor>3.8</max_load_factor>
    <min_load_factor unit="nd">-1.52</min_load_factor>
    <never_exceed_speed unit="kt">163</never_exceed_speed>
  </limits>
</vehicle>
