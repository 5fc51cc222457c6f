#pragma once
// Which model the scene draws for an aircraft, and the sizes it needs: data, not code that names
// aircraft. Read from <aircraft_dir>/visual.xml (docs/scene.md); a folder without one is drawn as
// the fixed-wing model (the C172's).
#include <filesystem>

#include <osg/Vec3d>

namespace flightsim::scene {

struct RotorVisual {
  osg::Vec3d hub_body_m;  // body axes, from the reference centre of mass
  double radius_m = 0.0;
  int blades = 2;
  double gear_ratio = 1.0;  // turns per main rotor turn (the tail rotor's)
};

struct AircraftVisual {
  enum class Kind { Airplane, Rotorcraft };
  Kind kind = Kind::Airplane;
  RotorVisual main_rotor, tail_rotor;  // Rotorcraft only
};

/// Throws fdm::FileError (file, line, element, what was expected and found) on a malformed file.
AircraftVisual read_aircraft_visual(const std::filesystem::path& aircraft_dir);

}  // namespace flightsim::scene
