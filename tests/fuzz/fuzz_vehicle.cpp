// libFuzzer target for the vehicle reader (fdm::parse_vehicle).
// Contract under test: for any input the reader returns a valid vehicle or throws fdm::FileError
// whose message starts with the file name. Any other exception escapes and is reported as a crash;
// a FileError with a bad message, or an accepted vehicle with non-finite or unphysical mass
// properties, aborts.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string_view>

#include "contract.h"
#include "fdm/file_error.h"
#include "fdm/vehicle_reader.h"

namespace {

using flightsim::fuzz::contract_violation;

void check_vehicle(const fdm::Vehicle& v) {
  const fdm::MassProperties& m = v.mass();
  if (!(std::isfinite(m.mass_kg) && m.mass_kg > 0.0)) contract_violation("accepted a non-positive or non-finite mass");
  if (!m.first_moment_kgm.allFinite()) contract_violation("accepted a non-finite first moment");
  if (!m.inertia_kgm2.allFinite()) contract_violation("accepted a non-finite inertia");
  if (!m.generalized_mass_inverse.allFinite()) contract_violation("accepted a singular mass matrix");
  if (v.mass_elements().empty()) contract_violation("accepted a vehicle without mass elements");
  const fdm::Limits& l = v.limits();
  if (l.max_load_factor && !(std::isfinite(*l.max_load_factor) && *l.max_load_factor > 0.0))
    contract_violation("accepted a max_load_factor that is not positive and finite");
  if (l.min_load_factor && !(std::isfinite(*l.min_load_factor) && *l.min_load_factor < 0.0))
    contract_violation("accepted a min_load_factor that is not negative and finite");
  if (l.never_exceed_ias_mps && !(std::isfinite(*l.never_exceed_ias_mps) && *l.never_exceed_ias_mps > 0.0))
    contract_violation("accepted a never_exceed_speed that is not positive and finite");
  for (const auto& e : v.mass_elements()) {
    if (e.name.empty()) contract_violation("accepted a mass element without a name");
    if (!(std::isfinite(e.mass_kg) && e.mass_kg > 0.0)) contract_violation("accepted an element mass", e.name);
    if (!e.cm_body_m.allFinite() || !e.inertia_cm_kgm2.allFinite())
      contract_violation("accepted a non-finite element", e.name);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::filesystem::path name = "fuzz/vehicle.xml";
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  flightsim::fuzz::expect_value_or_file_error(name, [&] {
    const auto v = fdm::parse_vehicle(xml, name);
    if (!v) contract_violation("parse_vehicle returned null");
    check_vehicle(*v);
  });
  return 0;
}
