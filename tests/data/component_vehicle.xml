<?xml version="1.0"?>
<!-- Every element of the component sections of docs/file-formats.md, read by
     tests/fdm/test_component_readers.cpp and compared with the same components built in code. -->
<vehicle name="component test aircraft">
  <description>A C172-like aircraft: half-wings, stabilizers, fuselage, tricycle gear, IO-320 and 75 in propeller.</description>
  <mass_properties>
    <element name="airframe">
      <mass unit="kg">1000</mass>
      <cm unit="m">0 0 0</cm>
      <inertia unit="kg*m2"><ixx>1300</ixx><iyy>1800</iyy><izz>2700</izz></inertia>
    </element>
  </mass_properties>
  <aerodynamics>
    <half_wing side="left">
      <aerodynamic_centre unit="m">0.2 -2.5 -0.3</aerodynamic_centre>
      <area unit="m2">8.1</area>
      <chord unit="m">1.5</chord>
      <lift_coefficient>
        <table x="alpha" x_unit="deg">
          -10 -0.6
            0  0.3
           16  1.5
           20  1.2
        </table>
      </lift_coefficient>
      <drag_coefficient>
        <table x="alpha" x_unit="deg">
          -10 0.05
            0 0.03
           20 0.2
        </table>
      </drag_coefficient>
      <pitch_coefficient>-0.02</pitch_coefficient>
      <side_force_coefficient>
        <table x="beta" x_unit="rad">
          -0.5  0.1
           0.5 -0.1
        </table>
      </side_force_coefficient>
      <roll_coefficient>
        <table x="beta" x_unit="deg">
          -30  0.05
           30 -0.05
        </table>
      </roll_coefficient>
      <yaw_coefficient>0.001</yaw_coefficient>
      <flaps>
        <max_deflection unit="deg">30</max_deflection>
        <lift_coefficient>
          <table x="deflection" x_unit="deg">
             0 0
            10 0.2
            30 0.5
          </table>
        </lift_coefficient>
        <drag_coefficient>
          <table x="deflection" x_unit="deg">
             0 0
            30 0.06
          </table>
        </drag_coefficient>
        <pitch_coefficient>-0.05</pitch_coefficient>
      </flaps>
      <ailerons>
        <max_deflection unit="deg">15</max_deflection>
        <lift_per_deflection unit="1/rad">0.5</lift_per_deflection>
        <drag_per_deflection unit="1/deg">0.0005</drag_per_deflection>
      </ailerons>
    </half_wing>
    <half_wing side="right">
      <aerodynamic_centre unit="ft">0.65616797900262467 8.2020997375328086 -0.98425196850393704</aerodynamic_centre>
      <area unit="m2">8.1</area>
      <chord unit="m">1.5</chord>
      <lift_coefficient>
        <table x="alpha" x_unit="rad">
          -0.17453292519943295 -0.6
           0                    0.3
           0.27925268031909273  1.5
           0.3490658503988659   1.2
        </table>
      </lift_coefficient>
      <drag_coefficient>0.03</drag_coefficient>
      <ailerons>
        <max_deflection unit="deg">15</max_deflection>
        <lift_per_deflection unit="1/rad">0.5</lift_per_deflection>
      </ailerons>
    </half_wing>
    <horizontal_stabilizer>
      <aerodynamic_centre unit="m">-4.6 0 -0.2</aerodynamic_centre>
      <area unit="m2">3.3</area>
      <incidence unit="deg">-1.5</incidence>
      <downwash_gradient>0.35</downwash_gradient>
      <lift_coefficient>
        <table x="alpha" x_unit="deg">
          -20 -1.2
           20  1.2
        </table>
      </lift_coefficient>
      <drag_coefficient>0.01</drag_coefficient>
      <elevator>
        <max_deflection unit="deg">25</max_deflection>
        <lift_per_deflection unit="1/rad">2.1</lift_per_deflection>
        <drag_per_deflection unit="1/rad">0.05</drag_per_deflection>
      </elevator>
      <trim_tab>
        <max_deflection unit="deg">10</max_deflection>
        <lift_per_deflection unit="1/rad">0.4</lift_per_deflection>
      </trim_tab>
    </horizontal_stabilizer>
    <vertical_stabilizer>
      <aerodynamic_centre unit="m">-4.9 0 -0.9</aerodynamic_centre>
      <area unit="m2">1.7</area>
      <side_force_coefficient>
        <table x="beta" x_unit="deg">
          -20  1.0
           20 -1.0
        </table>
      </side_force_coefficient>
      <drag_coefficient>0.012</drag_coefficient>
      <rudder>
        <max_deflection unit="deg">16</max_deflection>
        <side_force_per_deflection unit="1/rad">1.3</side_force_per_deflection>
      </rudder>
    </vertical_stabilizer>
    <fuselage>
      <reference_point unit="m">0.5 0 0.2</reference_point>
      <reference_area unit="m2">2</reference_area>
      <reference_length unit="m">6</reference_length>
      <lift_coefficient>0.05</lift_coefficient>
      <drag_coefficient>
        <table x="alpha" x_unit="deg">
          -10 0.05
            0 0.03
           10 0.05
        </table>
      </drag_coefficient>
      <pitch_coefficient>-0.03</pitch_coefficient>
      <side_force_coefficient>0.2</side_force_coefficient>
      <roll_coefficient>0.01</roll_coefficient>
      <yaw_coefficient>0.02</yaw_coefficient>
    </fuselage>
  </aerodynamics>
  <landing_gear>
    <leg name="nose">
      <attachment unit="m">1.2 0 0.5</attachment>
      <contact unit="m">1.2 0 1.0</contact>
      <spring unit="lbf/ft">1800</spring>
      <damping unit="lbf*s/ft">600</damping>
      <max_steer unit="deg">10</max_steer>
    </leg>
    <leg name="left main">
      <attachment unit="m">-0.4 -1.1 0.4</attachment>
      <contact unit="m">-0.4 -1.1 0.9</contact>
      <spring unit="lbf/ft">5400</spring>
      <damping unit="lbf*s/ft">1600</damping>
      <rebound_damping unit="lbf*s/ft">1000</rebound_damping>
      <friction surface="grass" wet="true"/>
      <brake group="left"><max_fraction>0.8</max_fraction></brake>
      <breakaway unit="cm">2</breakaway>
      <bristle_damping_ratio>0.5</bristle_damping_ratio>
      <stick_speed unit="m/s">0.1</stick_speed>
    </leg>
    <leg name="right main">
      <attachment unit="m">-0.4 1.1 0.4</attachment>
      <contact unit="m">-0.4 1.1 0.9</contact>
      <spring unit="N/m">78810</spring>
      <damping unit="N*s/m">23350</damping>
      <friction><static>0.8</static><kinetic>0.6</kinetic><rolling>0.02</rolling></friction>
      <brake group="right"/>
    </leg>
  </landing_gear>
  <propulsion>
    <engine_propeller name="engine" rotation="clockwise">
      <hub unit="m">1.5 0 0.2</hub>
      <axis>1 0 0</axis>
      <gear_ratio>1</gear_ratio>
      <shaft_inertia unit="kg*m2">1.67</shaft_inertia>
      <propeller_inertia unit="kg*m2">1.4</propeller_inertia>
      <catch_speed unit="rpm">300</catch_speed>
      <stall_speed unit="rpm">200</stall_speed>
      <initial_speed unit="rpm">2000</initial_speed>
      <initially_running>true</initially_running>
      <piston_engine>
        <max_power unit="hp">160</max_power>
        <rated_speed unit="rpm">2700</rated_speed>
        <min_manifold_pressure unit="inHg">10</min_manifold_pressure>
        <max_manifold_pressure unit="inHg">28.5</max_manifold_pressure>
        <bsfc unit="lb/(hp*h)">0.32</bsfc>
        <single_magneto_loss>0.1</single_magneto_loss>
        <starter>
          <stall_torque unit="ft*lbf">64</stall_torque>
          <free_speed unit="rpm">1100</free_speed>
        </starter>
      </piston_engine>
      <propeller>
        <diameter unit="in">75</diameter>
        <thrust_coefficient>
          <table x="J">
            0.0 0.073
            0.1 0.073
            0.2 0.072
            0.3 0.071
            0.4 0.069
            0.5 0.066
            0.6 0.062
            0.7 0.055
            0.8 0.045
            0.9 0.034
            1.0 0.024
            1.1 0.013
            1.2 -0.006
            1.3 -0.013
            1.4 -0.024
            1.5 -0.034
            1.6 -0.045
            1.7 -0.055
            1.8 -0.062
            1.9 -0.066
            2.0 -0.069
            2.1 -0.071
            2.2 -0.072
            2.3 -0.073
            5.0 -0.073
          </table>
        </thrust_coefficient>
        <power_coefficient>
          <table x="J">
            0.0 0.0660
            0.1 0.0700
            0.2 0.0700
            0.3 0.0660
            0.4 0.0600
            0.5 0.0530
            0.6 0.0501
            0.7 0.0469
            0.8 0.0426
            0.9 0.0360
            1.0 0.0282
            1.1 0.0191
            1.2 0.0155
            1.3 0.0191
            1.4 0.0282
            1.5 0.0360
            1.6 0.0426
            1.7 0.0469
            1.8 0.0501
            1.9 0.0516
            2.0 0.0525
            2.1 0.0525
            2.2 0.0522
            2.3 0.0511
            2.4 0.0504
            5.0 0.0493
          </table>
        </power_coefficient>
        <thrust_factor>
          <table x="tip_mach">
            0.85 1.0
            1.05 0.8
          </table>
        </thrust_factor>
        <power_factor>
          <table x="tip_mach">
            0.85 1.0
            1.05 1.8
            2.00 1.4
          </table>
        </power_factor>
      </propeller>
    </engine_propeller>
  </propulsion>
  <limits>
    <max_load_factor>3.8</max_load_factor>
  </limits>
</vehicle>
