<?xml version="1.0"?>
<!-- Robinson R44 Raven I at its 2400 lb maximum gross weight. Published data: refdata
     r44_rotorcraft/r44_published_data.csv ("csv" below, rows named by quantity). Everything the
     public data does not give (README section 5: blade chord, twist, airfoil, blade mass, Lock number,
     inertias, drag areas) is an ESTIMATE, with its reasoning here and in README.md beside this file.

     BODY AXES: x forward, y right, z down, ORIGIN = the centre of mass at 2400 lb (mid CG range). -->
<vehicle name="Robinson R44 Raven I">
  <description>Robinson R44 Raven I, 2400 lb, O-540 derated to 225 hp takeoff / 205 hp continuous.</description>
  <mass_properties>
    <!-- csv max_gross_weight 2400 lb = empty 1450 lb (csv empty_weight) + crew, payload and 184 lb of fuel.
         One element at the centre of mass (the loading's distribution is not modelled). Inertias about
         the centre of mass: ESTIMATE, scaled from light helicopters of similar size (mass 1089 kg,
         fuselage 8.9 m, rotor 10 m): roll 900, pitch 2700, yaw 2200 kg m2, no products. -->
    <element name="helicopter, crew and payload">
      <mass unit="lb">2216</mass>
      <cm unit="m">0 0 0</cm>
      <inertia unit="kg*m2"><ixx>900</ixx><iyy>2700</iyy><izz>2200</izz></inertia>
    </element>
    <!-- csv fuel_main_tank 30.6 US gal usable at 6 lb/gal = 184 lb: the main tank sits near the mast,
         taken at the centre of mass (so the centre of mass stays put as it burns). -->
    <fuel_tank name="main">
      <cm unit="m">0 0 0</cm>
      <capacity unit="lb">184</capacity>
      <contents unit="lb">184</contents>
    </fuel_tank>
  </mass_properties>
  <aerodynamics>
    <!-- Fuselage: ESTIMATE. Equivalent flat-plate drag area f = 0.64 m2 (f / A = 0.008 of the 79.46 m2
         disc, the low end of the 0.007-0.02 of light helicopters in Leishman, Principles of Helicopter
         Aerodynamics, 2nd ed., sec. 5.4); vertical drag area about 5 m2 (plan area of cabin and tail boom,
         ~ 8 m2, times a bluff-body coefficient ~ 0.6); side area about 6 m2. Reference area 1 m2, so the
         coefficients are drag areas. Prouty (Helicopter Performance, Stability and Control, table 4.3) gives
         5.0 ft2 = 0.46 m2 for the OH-6A at 2550 lb, a famously clean four-seat helicopter, and advises adding
         20 % to any estimate: 0.56 m2; the R44's exposed mast, skids and cabin shape put it above that.
         The drag against alpha is the crossflow form f(alpha) = f0 + (f90 - f0) sin^2 alpha (the flow
         across the body adds its normal drag as sin^2), tabulated every 2.5 deg near 0 where cruise flies
         (alpha -4 to -7 deg), so that the linear interpolation stays within 0.002 m2 of it (30 deg steps
         overestimated the cruise drag by a quarter: 0.82 m2 at -5 deg against 0.67).
         Side force: the same crossflow on the side area, its part across the flow,
         C_Y = -6 sin(beta) |sin(beta)| cos(beta) m2. It vanishes at beta = 90 deg, where all of the
         crossflow force is along the flow: there the drag (alpha is then +-90 deg) is 5 m2, the vertical
         area standing in for the side area; a side force there would act across a flow whose alpha is
         undefined, and flipped up or down as the roll attitude crossed zero (no trim in sideward flight).
         No lift and no moment tables: not known, and small beside the rotor. -->
    <fuselage>
      <reference_point unit="m">0 0 0</reference_point>
      <reference_area unit="m2">1</reference_area>
      <reference_length unit="m">1</reference_length>
      <drag_coefficient>
        <table x="alpha" x_unit="deg">
          -90 5.0
          -75 4.708
          -60 3.91
          -45 2.82
          -30 1.73
          -20 1.15
          -15 0.932
          -10 0.771
          -7.5 0.714
          -5 0.673
          -2.5 0.648
            0 0.64
          2.5 0.648
            5 0.673
          7.5 0.714
           10 0.771
           15 0.932
           20 1.15
           30 1.73
           45 2.82
           60 3.91
           75 4.708
           90 5.0
        </table>
      </drag_coefficient>
      <side_force_coefficient>
        <table x="beta" x_unit="deg">
          -90 0.0
          -75 1.449
          -60 2.25
          -45 2.121
          -30 1.299
          -20 0.66
          -15 0.388
          -10 0.178
           -5 0.045
            0 0.0
            5 -0.045
           10 -0.178
           15 -0.388
           20 -0.66
           30 -1.299
           45 -2.121
           60 -2.25
           75 -1.449
           90 0.0
        </table>
      </side_force_coefficient>
    </fuselage>
    <!-- Horizontal stabilizer: ESTIMATE, 0.55 m2 at the tail (5.3 m aft), lift slope 3.5 /rad (aspect ratio
         ~ 4) to a stall at 15 deg; no incidence. Rotor wake on the tail is not modelled. Drag: 0.01 plus the
         induced drag C_L^2 / (pi e A), e = 0.8, A = 4, to the stall; beyond it a flat plate, 1.2 sin^2 alpha. -->
    <horizontal_stabilizer>
      <aerodynamic_centre unit="m">-5.3 0 -0.3</aerodynamic_centre>
      <area unit="m2">0.55</area>
      <lift_coefficient>
        <table x="alpha" x_unit="deg">
          -90 0.0
          -15 -0.92
           15 0.92
           90 0.0
        </table>
      </lift_coefficient>
      <drag_coefficient>
        <table x="alpha" x_unit="deg">
          -90 1.2
          -60 0.9
          -45 0.6
          -30 0.3
          -15 0.0942
          -10 0.0474
           -5 0.0194
            0 0.01
            5 0.0194
           10 0.0474
           15 0.0942
           30 0.3
           45 0.6
           60 0.9
           90 1.2
        </table>
      </drag_coefficient>
    </horizontal_stabilizer>
    <!-- Vertical fin (upper and lower): ESTIMATE, 0.6 m2 at the tail, side force slope 3 /rad, stall at 15 deg.
         Drag as the horizontal one's, with the aspect ratio of that slope, 2 pi A / (A + 2) = 3: A = 1.8. -->
    <vertical_stabilizer>
      <aerodynamic_centre unit="m">-5.6 0 -0.5</aerodynamic_centre>
      <area unit="m2">0.6</area>
      <side_force_coefficient>
        <table x="beta" x_unit="deg">
          -90 0.0
          -15 0.79
           15 -0.79
           90 0.0
        </table>
      </side_force_coefficient>
      <drag_coefficient>
        <table x="beta" x_unit="deg">
          -90 1.2
          -60 0.9
          -45 0.6
          -30 0.3
          -15 0.148
          -10 0.0713
           -5 0.0253
            0 0.01
            5 0.0253
           10 0.0713
           15 0.148
           30 0.3
           45 0.6
           60 0.9
           90 1.2
        </table>
      </drag_coefficient>
    </vertical_stabilizer>
  </aerodynamics>
  <landing_gear>
    <!-- Skids as four contact points at the ends of the two skid tubes. ESTIMATES: track 2.18 m (y = +-1.09),
         contacts 1.1 m ahead of and 1.3 m behind the centre of mass, which is 1.25 m above the ground.
         Stiffness: 5 cm static deflection at 2400 lb on four points (53 kN/m each); damping half of the
         critical value for a quarter of the mass. Skid on concrete: sliding friction; the "rolling" friction
         is the sliding one too (a skid does not roll), so a skid grips alike in every direction.
         Strokes, ESTIMATES: each skid point's compression in a level drop at the 3.1 m/s reserve-energy sink
         rate of <limits> (27.725, 27.727), front 0.158 m and rear 0.141 m, rounded up to the centimetre: a
         touchdown within the limit does not bottom the skids (docs/realtime.md). -->
    <leg name="left front skid">
      <attachment unit="m">1.1 -1.09 1.05</attachment>
      <contact unit="m">1.1 -1.09 1.25</contact>
      <spring unit="N/m">53000</spring>
      <damping unit="N*s/m">3800</damping>
      <stroke unit="m">0.16</stroke>
      <friction><static>0.6</static><kinetic>0.45</kinetic><rolling>0.45</rolling></friction>
    </leg>
    <leg name="right front skid">
      <attachment unit="m">1.1 1.09 1.05</attachment>
      <contact unit="m">1.1 1.09 1.25</contact>
      <spring unit="N/m">53000</spring>
      <damping unit="N*s/m">3800</damping>
      <stroke unit="m">0.16</stroke>
      <friction><static>0.6</static><kinetic>0.45</kinetic><rolling>0.45</rolling></friction>
    </leg>
    <leg name="left rear skid">
      <attachment unit="m">-1.3 -1.09 1.05</attachment>
      <contact unit="m">-1.3 -1.09 1.25</contact>
      <spring unit="N/m">53000</spring>
      <damping unit="N*s/m">3800</damping>
      <stroke unit="m">0.15</stroke>
      <friction><static>0.6</static><kinetic>0.45</kinetic><rolling>0.45</rolling></friction>
    </leg>
    <leg name="right rear skid">
      <attachment unit="m">-1.3 1.09 1.05</attachment>
      <contact unit="m">-1.3 1.09 1.25</contact>
      <spring unit="N/m">53000</spring>
      <damping unit="N*s/m">3800</damping>
      <stroke unit="m">0.15</stroke>
      <friction><static>0.6</static><kinetic>0.45</kinetic><rolling>0.45</rolling></friction>
    </leg>
  </landing_gear>
  <rotors>
    <!-- csv main_rotor_type: semi-rigid (teetering), 2 blades; American rotors turn counter-clockwise seen
         from above. csv main_rotor_diameter 33 ft: R = 5.029 m. Hub: csv height 10 ft 9 in to the top of
         the head, the hub ~ 3.0 m above the ground, 1.75 m above the centre of mass; 0.05 m behind it
         (the centre of mass just ahead of the mast, mid CG range: ESTIMATE). Shaft tilt: not published, 0. -->
    <main_rotor rotation="counterclockwise">
      <hub unit="m">-0.05 0 -1.75</hub>
      <shaft_tilt unit="deg">0</shaft_tilt>
      <blades>
        <radius unit="m">5.029</radius>
        <count>2</count>
        <chord unit="m">0.254</chord>    <!-- ESTIMATE: 10 in, the chord commonly quoted for the R44 blade (not in refdata) -->
        <lift_slope unit="1/rad">5.73</lift_slope>  <!-- 2 pi less 9 % for the finite-blade and compressibility mix -->
        <tip_loss>0.97</tip_loss>        <!-- Prandtl's B = 1 - sqrt(2 C_T) / N_b = 0.965 at C_T 0.0025 -->
        <twist unit="deg">-6</twist>     <!-- ESTIMATE: typical linear washout of a light helicopter blade -->
        <!-- Profile drag of a NACA 0012-class section against the mean blade angle of attack (Leishman's
             example polar, ch. 3: 0.0087 - 0.0216 alpha + 0.4 alpha^2) -->
        <drag_0>0.0087</drag_0>
        <drag_1>-0.0216</drag_1>
        <drag_2>0.4</drag_2>
        <induced_power_factor>1.15</induced_power_factor>  <!-- kappa in hover, Leishman ch. 3 -->
      </blades>
      <!-- ESTIMATE: a 27 kg blade (with its tip weight) as a uniform rod: J_B = m R^2 / 3, S_B = m R / 2;
           Lock number rho a c R^4 / J_B = 5.0 at sea level. -->
      <blade_flap_inertia unit="kg*m2">228</blade_flap_inertia>
      <blade_first_moment unit="kg*m">68</blade_first_moment>
      <!-- Blade pitch at 75 % radius. ESTIMATE: the low stop is rigged, as helicopter maintenance rigs it
           (an autorotation rpm check with the collective full down), for about 103 % rotor speed in a
           steady autorotation at maximum gross weight, sea level, 70 KIAS: 3 deg here (1 deg gave 122 %,
           4 deg 95 %). This is a calibration of the model to a rigging target, not a measured angle; the
           descent rate in autorotation is then a result. High stop 14 deg; hover OGE at 2400 lb needs about
           6 C_T / (sigma a) + 1.5 lambda_i = 7.7 deg. -->
      <collective><min unit="deg">3</min><max unit="deg">14</max></collective>
      <!-- Swashplate travel, ESTIMATE: not published. Forward: the certification basis (14 CFR 27.143(c))
           asks for a margin of cyclic control at V_NE; at 130 kt the disc must lean forward by the
           rotor's blowback, 2 mu (4/3 theta + lambda) ~ 7 deg, plus the thrust tilt of the drag,
           D / W ~ 0.1 rad, less the fuselage's nose-down attitude: 14 deg leaves a margin. Aft 8, 7 either side. -->
      <cyclic><forward unit="deg">14</forward><aft unit="deg">8</aft><left unit="deg">7</left><right unit="deg">7</right></cyclic>
    </main_rotor>
    <!-- csv tail_rotor_diameter 4 ft 10 in: R = 0.737 m, 2 blades. Hub 5.9 m behind the mast (csv length
         38 ft 3 in less the main rotor radius and the tail rotor radius) and 0.6 m above the centre of mass.
         Thrust to the right: it holds the nose against the counter-clockwise rotor's torque. -->
    <tail_rotor>
      <hub unit="m">-5.95 0 -0.6</hub>
      <thrust_axis>0 1 0</thrust_axis>
      <blades>
        <radius unit="m">0.737</radius>
        <count>2</count>
        <chord unit="m">0.13</chord>      <!-- ESTIMATE: 5.1 in -->
        <lift_slope unit="1/rad">5.73</lift_slope>
        <tip_loss>0.97</tip_loss>
        <twist unit="deg">0</twist>
        <drag_0>0.0087</drag_0>
        <drag_1>-0.0216</drag_1>
        <drag_2>0.4</drag_2>
        <induced_power_factor>1.15</induced_power_factor>
      </blades>
      <gear_ratio>6.15</gear_ratio>  <!-- ESTIMATE: a tip speed of 194 m/s at 100 %, close to the main rotor's -->
      <pitch><full_left unit="deg">22</full_left><full_right unit="deg">-8</full_right></pitch>  <!-- ESTIMATE -->
    </tail_rotor>
    <drive>
      <gear_ratio>6.662</gear_ratio>  <!-- csv engine_rpm_at_102pct 2718 / (1.02 * 400 rpm) -->
      <!-- ESTIMATE: two blades of 228 kg m2 about the teeter axis plus hub, tail rotor and drive train. -->
      <rotor_inertia unit="kg*m2">490</rotor_inertia>
      <engine_inertia unit="kg*m2">1.0</engine_inertia>  <!-- ESTIMATE: crankshaft, cooling fan, clutch sheave -->
      <rotor_speed unit="rpm">400</rotor_speed>           <!-- csv main_rotor_speed_100pct -->
      <low_rpm_warning>0.97</low_rpm_warning>            <!-- the R44's low rotor rpm horn -->
      <catch_speed unit="rpm">300</catch_speed>
      <stall_speed unit="rpm">200</stall_speed>
      <!-- Governor: csv rotor_speed_power_on_max 408 rpm = 102 %; active above 80 %. Gains: ESTIMATE, a time
           constant of about 1 s on the rotor speed (5 % throttle per percent of error) and an integral
           time of 2.5 s. -->
      <governor>
        <set_point>1.02</set_point>
        <engage>0.80</engage>
        <gain>0.05</gain>
        <integral>2</integral>
        <washout unit="s">1</washout>
      </governor>
      <correlator><idle>0.15</idle><per_collective>0.6</per_collective></correlator>  <!-- ESTIMATE -->
      <initial_rotor_speed unit="rpm">0</initial_rotor_speed>
      <initially_running>false</initially_running>
      <!-- csv engine: Lycoming O-540-F1B5, 260 hp nameplate (at 2800 rpm) derated in the R44 to 225 hp for
           takeoff and 205 hp continuous at 2718 rpm (csv engine_takeoff_power_5min, _max_continuous_power):
           the derating is a manifold pressure limit the pilot keeps, not a different engine. -->
      <piston_engine>
        <max_power unit="hp">260</max_power>
        <rated_speed unit="rpm">2800</rated_speed>
        <min_manifold_pressure unit="inHg">10</min_manifold_pressure>
        <max_manifold_pressure unit="inHg">29.0</max_manifold_pressure>
        <bsfc unit="lb/(hp*h)">0.45</bsfc>  <!-- ESTIMATE: csv fuel_consumption 15 US gal/h at cruise (~ 190 hp) -->
        <single_magneto_loss>0.1</single_magneto_loss>
        <starter>
          <stall_torque unit="ft*lbf">100</stall_torque>
          <free_speed unit="rpm">1000</free_speed>
        </starter>
      </piston_engine>
    </drive>
  </rotors>
  <limits>
    <never_exceed_speed unit="kt">130</never_exceed_speed>  <!-- csv max_speed_Vne -->
    <!-- 14 CFR 27.725: the skid gear's limit drop test is from 13 in, sqrt(2 g 0.33 m) = 2.54 m/s;
         27.727 asks for the reserve energy of 1.5 times that height: 2.54 sqrt(1.5) = 3.1 m/s. -->
    <max_touchdown_sink_rate unit="m/s">3.1</max_touchdown_sink_rate>
  </limits>
</vehicle>
