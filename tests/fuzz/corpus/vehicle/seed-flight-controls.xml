<?xml version="1.0"?>
<vehicle name="with flight controls">
  <mass_properties>
    <element name="body">
      <mass unit="kg">1000</mass>
      <cm unit="m">0 0 0</cm>
      <inertia unit="kg*m2"><ixx>1000</ixx><iyy>2000</iyy><izz>2500</izz><ixz>50</ixz></inertia>
    </element>
  </mass_properties>
  <flight_controls>
    <channel input="pitch">
      <gearing>
        <table x="input">
          -1 -1
           0  0
           1  1
        </table>
      </gearing>
    </channel>
    <channel input="flaps">
      <full_travel_time unit="s">9</full_travel_time>
    </channel>
    <channel input="pitch_trim">
      <gearing><table x="input">-1 -0.5
1 0.5</table></gearing>
      <full_travel_time unit="min">0.1</full_travel_time>
    </channel>
  </flight_controls>
</vehicle>
