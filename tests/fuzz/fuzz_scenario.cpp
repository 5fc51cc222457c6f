// libFuzzer target for the scenario reader (fdm::parse_scenario).
// Contract under test: for any input the reader returns a valid scenario or throws fdm::FileError
// whose message starts with the file name. Any other exception escapes and is reported as a crash;
// a FileError with a bad message, or an accepted scenario with non-finite or out-of-range values,
// aborts. The accepted scenario's environment is also built (it must not throw either).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string_view>

#include "contract.h"
#include "fdm/file_error.h"
#include "fdm/scenario.h"

namespace {

using flightsim::fuzz::contract_violation;

void check_finite(double v, const char* what) {
  if (!std::isfinite(v)) contract_violation("accepted a non-finite value", what);
}

void check_scenario(const fdm::Scenario& s) {
  if (s.name.empty()) contract_violation("accepted a scenario without a name");
  if (s.vehicle_file.empty()) contract_violation("accepted a scenario without a vehicle file");
  check_finite(s.isa_offset_K, "isa_offset");
  double previous = -INFINITY;
  for (const auto& l : s.wind_layers) {
    check_finite(l.altitude_m, "wind layer altitude");
    if (!l.wind_ned_mps.allFinite()) contract_violation("accepted a non-finite wind");
    if (!(l.altitude_m > previous)) contract_violation("accepted wind layers out of order");
    previous = l.altitude_m;
  }
  const fdm::InitialConditions& ic = s.initial;
  check_finite(ic.position.latitude_rad, "latitude");
  check_finite(ic.position.longitude_rad, "longitude");
  check_finite(ic.position.height_m, "altitude");
  if (!ic.vel_ned_mps.allFinite()) contract_violation("accepted a non-finite velocity_ned");
  if (ic.airspeed_mps) check_finite(*ic.airspeed_mps, "airspeed");
  check_finite(ic.airspeed_angles.alpha_rad, "alpha");
  check_finite(ic.airspeed_angles.beta_rad, "beta");
  check_finite(ic.attitude.roll_rad, "roll");
  check_finite(ic.attitude.pitch_rad, "pitch");
  check_finite(ic.attitude.heading_rad, "heading");
  if (!ic.omega_body_rps.allFinite()) contract_violation("accepted non-finite body rates");
  check_finite(s.duration_s, "duration");
  check_finite(s.step_s, "step");
  check_finite(s.output_interval_s, "output_interval");
  if (!(s.step_s > 0.0)) contract_violation("accepted a non-positive step");
  if (s.duration_s > 0.0 && s.step_count() == 0) contract_violation("accepted a duration of zero steps");
  if (s.steps_per_output() == 0) contract_violation("accepted an output interval of zero steps");
  (void)s.environment();  // must not throw: the reader has checked what the constructors check
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::filesystem::path name = "fuzz/scenario.xml";
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  flightsim::fuzz::expect_value_or_file_error(name, [&] {
    check_scenario(fdm::parse_scenario(xml, name));
  });
  return 0;
}
