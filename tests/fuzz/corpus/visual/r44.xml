<?xml version="1.0"?>
<!-- How the scene draws the R44 (docs/scene.md): the model kind and the parts whose size and place
     the flight model also knows, in body axes (x forward, y right, z down, origin at the reference
     centre of mass of aircraft.xml). Rotors from aircraft.xml (refdata r44_published_data.csv:
     main rotor 33 ft, tail rotor 4 ft 10 in = 58 in, two blades each); the tail rotor sits on the
     left side of the boom, 0.25 m out. -->
<visual model="rotorcraft">
  <main_rotor>
    <hub unit="m">-0.05 0 -1.75</hub>
    <radius unit="m">5.029</radius>
    <blades>2</blades>
  </main_rotor>
  <tail_rotor>
    <hub unit="m">-5.95 -0.25 -0.6</hub>
    <radius unit="m">0.737</radius>
    <blades>2</blades>
    <gear_ratio>6.15</gear_ratio>
  </tail_rotor>
  <!-- The pilot's seat (the right front seat, the R44's pilot in command) and the instrument
       console between the front seats, its face tilted back towards the pilots. ESTIMATES from
       the cabin as drawn and cockpit photographs: the eye 1.15 m ahead of the mast, 0.33 m right
       of the centreline and 1.63 m above the ground (skids at z = 1.25 m); the console's top row
       0.6 m ahead of and 0.4 m below the eye, four instruments a row (panel.xml), 3 in dials
       0.09 m apart; the head at rest 14 deg down, so both rows show below the horizon. -->
  <cockpit>
    <eye unit="m">1.10 0.33 -0.38</eye>
    <head_pitch unit="deg">-14</head_pitch>
    <panel>
      <first_centre unit="m">1.72 -0.135 0.02</first_centre>
      <spacing unit="m">0.09</spacing>
      <dial_radius unit="m">0.035</dial_radius>
      <tilt unit="deg">35</tilt>
    </panel>
  </cockpit>
</visual>
