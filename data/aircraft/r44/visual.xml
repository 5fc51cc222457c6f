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
</visual>
