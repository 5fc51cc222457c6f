#pragma once
// Weight and balance for the new-flight dialog, without Qt: a loading (seats, baggage, fuel)
// checked by the FDM's own rule (Vehicle::with_loading), with the total mass and the centre of
// mass it gives, or the library's message for a loading outside the limits.
#include <optional>
#include <string>
#include <utility>

#include "fdm/loading.h"
#include "fdm/vehicle.h"

namespace flightsim::window {

struct LoadingCheck {
  std::string error;             // empty: within the limits
  double mass_kg = 0.0;          // with the loading (when there is no error)
  double cg_x_m = 0.0;           // centre of mass, body x (forward), m
  std::optional<std::pair<double, double>> cg_limits_x_m;  // forward and aft at that mass, if the file has an envelope
  bool ok() const { return error.empty(); }
};

LoadingCheck check_loading(const fdm::Vehicle& v, const fdm::Loading& loading);

/// The vehicle's own loading (its stations' and tanks' default masses) as a Loading.
fdm::Loading default_loading(const fdm::Vehicle& v);

}  // namespace flightsim::window
