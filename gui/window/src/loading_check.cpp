#include "flightsim/window/loading_check.h"

#include <exception>

namespace flightsim::window {

LoadingCheck check_loading(const fdm::Vehicle& v, const fdm::Loading& loading) {
  LoadingCheck c;
  try {
    const fdm::Vehicle loaded = v.with_loading(loading);
    c.mass_kg = loaded.mass().mass_kg;
    c.cg_x_m = loaded.mass().cm_body_m().x();
    if (!loaded.load_limits().cg_envelope.empty())
      c.cg_limits_x_m = fdm::cg_limits_at(loaded.load_limits().cg_envelope, c.mass_kg);
  } catch (const std::exception& e) {  // LoadingError, or a name the vehicle lacks
    c.error = e.what();
  }
  return c;
}

fdm::Loading default_loading(const fdm::Vehicle& v) {
  fdm::Loading l;
  for (const fdm::Station& s : v.stations()) l.station_mass_kg.emplace_back(s.name, s.mass_kg);
  for (const fdm::FuelTank& t : v.fuel_tanks()) l.fuel_mass_kg.emplace_back(t.name, t.initial_kg);
  return l;
}

}  // namespace flightsim::window
