<vehicle name="aero">
  <mass_properties><element name="a"><mass>1000</mass><cm>0 0 0</cm><inertia><ixx>1300</ixx><iyy>1800</iyy><izz>2700</izz></inertia></element></mass_properties>
  <aerodynamics>
    <half_wing side="left">
      <aerodynamic_centre>0.2 -2.5 -0.3</aerodynamic_centre><area>8.1</area><chord>1.5</chord>
      <lift_coefficient><table x="alpha" x_unit="deg">
        -10 -0.6
        16 1.5
      </table></lift_coefficient>
      <drag_coefficient>0.03</drag_coefficient>
      <flaps><max_deflection unit="deg">30</max_deflection><lift_coefficient><table x="deflection" x_unit="deg">0 0
30 0.5</table></lift_coefficient></flaps>
      <ailerons><max_deflection unit="deg">15</max_deflection><lift_per_deflection>0.5</lift_per_deflection></ailerons>
    </half_wing>
    <horizontal_stabilizer>
      <aerodynamic_centre>-4.6 0 -0.2</aerodynamic_centre><area>3.3</area><incidence unit="deg">-1</incidence>
      <downwash_gradient>0.35</downwash_gradient><lift_coefficient>0.1</lift_coefficient>
      <elevator><max_deflection unit="deg">25</max_deflection><lift_per_deflection>2</lift_per_deflection></elevator>
      <trim_tab><max_deflection unit="deg">10</max_deflection><lift_per_deflection>0.4</lift_per_deflection></trim_tab>
    </horizontal_stabilizer>
    <vertical_stabilizer>
      <aerodynamic_centre>-4.9 0 -0.9</aerodynamic_centre><area>1.7</area>
      <side_force_coefficient><table x="beta" x_unit="rad">-0.3 1
0.3 -1</table></side_force_coefficient>
      <rudder><max_deflection unit="deg">16</max_deflection><side_force_per_deflection>1.3</side_force_per_deflection></rudder>
    </vertical_stabilizer>
    <fuselage>
      <reference_point>0.5 0 0.2</reference_point><reference_area>2</reference_area><reference_length>6</reference_length>
      <pitch_coefficient>-0.03</pitch_coefficient><yaw_coefficient>0.02</yaw_coefficient>
    </fuselage>
  </aerodynamics>
</vehicle>
