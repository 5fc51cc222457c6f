#include "flightsim/window/vehicle_kind.h"

#include "fdm/flight_conditions.h"
#include "fdm/simulation.h"

namespace flightsim::window {

bool is_rotorcraft(const fdm::Vehicle& v, const fdm::Environment& env) {
  const fdm::Vehicle::ComponentStart start = v.component_start(true);
  fdm::InitialConditions ic;
  ic.in_flight = true;
  const fdm::FlightConditions fc = fdm::flight_conditions(fdm::initial_state(ic, env), env);
  return v.read(fc, start.continuous, start.discrete).rotor_rpm > 0.0;
}

}  // namespace flightsim::window
