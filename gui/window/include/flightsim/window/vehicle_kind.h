#pragma once
// What kind of aircraft a vehicle is, asked of the vehicle itself (never of its name): the window
// starts a helicopter with its twist grip open and gives its lever keys to the collective.
#include "fdm/environment.h"
#include "fdm/vehicle.h"

namespace flightsim::window {

/// True for a vehicle with a rotor: started in flight (engines running), its components report a
/// rotor speed. The criterion fdm's trim uses to choose the rotorcraft problem (fdm/trim.h).
bool is_rotorcraft(const fdm::Vehicle& v, const fdm::Environment& env);

}  // namespace flightsim::window
