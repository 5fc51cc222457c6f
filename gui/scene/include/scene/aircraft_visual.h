#pragma once
// Which model the scene draws for an aircraft, and the sizes it needs: data, not code that names
// aircraft. Read from <aircraft_dir>/visual.xml (docs/scene.md); a folder without one is drawn as
// the fixed-wing model (the C172's).
#include <filesystem>
#include <string_view>

#include <osg/Vec3d>

namespace flightsim::scene {

struct RotorVisual {
  osg::Vec3d hub_body_m;  // body axes, from the reference centre of mass
  double radius_m = 0.0;
  int blades = 2;
  double gear_ratio = 1.0;  // turns per main rotor turn (the tail rotor's)
};

/// Where the cockpit panel's grid lies in body axes (x forward, y right, z down, from the
/// reference centre of mass). The defaults are the C172's.
struct PanelPlacement {
  osg::Vec3d first_centre_body_m{0.66, -0.455, -0.27};  // the centre of the instrument at row 0, column 0
  double spacing_m = 0.095;  // between neighbouring instruments' centres (3 1/8 in dials and their bezels)
  double dial_radius_m = 0.038;
  double tilt_deg = 0.0;     // the face's normal tilted up from the horizontal (a console leans back)
};

/// The pilot's seat: the eye point and the head's rest, and the panel. The defaults are the
/// C172's left seat (an estimate: 0.6 m behind the panel, the glareshield 18 deg below the eye).
struct CockpitVisual {
  osg::Vec3d eye_body_m{0.10, -0.36, -0.50};
  double head_pitch_deg = -8.0;  // the rest: a pilot looks a little down the nose
  PanelPlacement panel;
};

struct AircraftVisual {
  enum class Kind { Airplane, Rotorcraft };
  Kind kind = Kind::Airplane;
  RotorVisual main_rotor, tail_rotor;  // Rotorcraft only
  CockpitVisual cockpit;
};

/// Throws fdm::FileError (file, line, element, what was expected and found) on a malformed file.
AircraftVisual read_aircraft_visual(const std::filesystem::path& aircraft_dir);
/// The same from text in memory (the fuzz target); `name` stands for the file in errors.
AircraftVisual parse_aircraft_visual(std::string_view xml, const std::filesystem::path& name);

}  // namespace flightsim::scene
