<vehicle name="engine">
  <mass_properties><element name="a"><mass>1000</mass><cm>0 0 0</cm><inertia><ixx>1300</ixx><iyy>1800</iyy><izz>2700</izz></inertia></element></mass_properties>
  <propulsion>
    <engine_propeller name="engine" rotation="anticlockwise">
      <hub>1.5 0 0.2</hub><axis>1 0 0.05</axis><gear_ratio>1</gear_ratio>
      <shaft_inertia>1.67</shaft_inertia><propeller_inertia unit="slug*ft2">1</propeller_inertia>
      <catch_speed unit="rpm">300</catch_speed><stall_speed unit="rpm">200</stall_speed>
      <initial_speed unit="rpm">2000</initial_speed><initially_running>true</initially_running>
      <piston_engine>
        <max_power unit="hp">160</max_power><rated_speed unit="rpm">2700</rated_speed>
        <min_manifold_pressure unit="inHg">10</min_manifold_pressure><max_manifold_pressure unit="inHg">28.5</max_manifold_pressure>
        <bsfc znit="lb/(hp*h)">0.пппппппппппппппппппппппппппппппппппппппппппппппппппппппппппппппппппппппппппппппппппппппппппппппп32</bsfc><single_magneto_loss>0.1</single_magneto_loss>
        <starter><stall_torque unit="ft*lbf">64</stall_torque><free_speed unit="rpm">1100</free_speed></starter>
      </piston_engine>
      <propeller>
        <diameter unit="in">75</diameter>
        <thrust_coefficient><table x="J">0 0.07
1 0.01
2 -0.05</table></thrust_coefficient>
        <power_coefficient><table x="J">0 0.05
2 0.01</table></power_coefficient>
        <thrust_factor><table x="tip_mach">0.85 1
1.05 0.8</table></thrust_factor>
        <power_factor>1</power_factor>
      </propeller>
    </engine_propeller>
  </propulsion>
</vehicle>
