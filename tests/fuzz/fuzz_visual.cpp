// libFuzzer target for the scene's visual.xml reader (scene::parse_aircraft_visual).
// Contract under test: for any input the reader returns a description or throws fdm::FileError
// whose message starts with the file name. An accepted description has finite sizes and places
// within the reader's bounds (rotors of positive radius, 2 to 8 blades, a positive gear ratio, a
// seat and panel of finite numbers with a positive spacing and radius).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

#include "contract.h"
#include "scene/aircraft_visual.h"

namespace {

using flightsim::fuzz::contract_violation;

void check_vector(const osg::Vec3d& v, const char* what) {
  if (!std::isfinite(v.x()) || !std::isfinite(v.y()) || !std::isfinite(v.z())) contract_violation("accepted a non-finite place", what);
}

void check_rotor(const flightsim::scene::RotorVisual& r, const char* what) {
  check_vector(r.hub_body_m, what);
  if (!(r.radius_m > 0.0) || !std::isfinite(r.radius_m)) contract_violation("accepted a rotor radius that is not positive", what);
  if (r.blades < 2 || r.blades > 8) contract_violation("accepted a blade count outside 2..8", what);
  if (!(r.gear_ratio > 0.0) || !std::isfinite(r.gear_ratio)) contract_violation("accepted a gear ratio that is not positive", what);
}

void check_visual(const flightsim::scene::AircraftVisual& v) {
  if (v.kind == flightsim::scene::AircraftVisual::Kind::Rotorcraft) {
    check_rotor(v.main_rotor, "main rotor");
    check_rotor(v.tail_rotor, "tail rotor");
  }
  const flightsim::scene::CockpitVisual& c = v.cockpit;
  check_vector(c.eye_body_m, "eye");
  check_vector(c.panel.first_centre_body_m, "panel");
  if (!std::isfinite(c.head_pitch_deg) || std::abs(c.head_pitch_deg) > 60.0) contract_violation("accepted a head pitch beyond 60 deg");
  if (!(c.panel.spacing_m > 0.0) || !(c.panel.dial_radius_m > 0.0)) contract_violation("accepted a panel spacing or dial radius that is not positive");
  if (!std::isfinite(c.panel.tilt_deg) || std::abs(c.panel.tilt_deg) > 80.0) contract_violation("accepted a panel tilt beyond 80 deg");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::filesystem::path name = "fuzz/visual.xml";
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  flightsim::fuzz::expect_value_or_file_error(name, [&] { check_visual(flightsim::scene::parse_aircraft_visual(xml, name)); });
  return 0;
}
