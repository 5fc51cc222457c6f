<visual model="airplane">
  <cockpit>
    <eye unit="m">0.1 -0.36 -0.5</eye>
    <head_pitch unit="deg">-8</head_pitch>
    <panel><first_centre unit="m">0.66 -0.455 -0.27</first_centre><spacing unit="m">0.095</spacing>
      <dial_radius unit="m">0.038</dial_radius><tilt unit="deg">0</tilt></panel>
  </cockpit>
</visual>
