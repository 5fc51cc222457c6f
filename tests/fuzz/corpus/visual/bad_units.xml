<visual model="rotorcraft">
  <main_rotor><hub unit="ft">0 0 -1</hub><radius unit="m">nan</radius><blades>9</blades></main_rotor>
</visual>
