#pragma once
// A start at rest on the landing gear: the vehicle placed at a point of the ground with its
// heading, lowered until its gear carries its weight, and let settle with the parking brake set.
#include <memory>
#include <optional>
#include <string_view>

#include "fdm/environment.h"
#include "fdm/heightfield_terrain.h"
#include "fdm/simulation.h"
#include "fdm/vehicle.h"

namespace fdm {

struct GroundStart {
  Geodetic position;        // latitude and longitude (the height is found)
  double heading_rad = 0.0;
  double settle_s = 3.0;    // how long it settles before time zero
};

/// The initial conditions of the vehicle at rest on its gear. Throws std::runtime_error if the
/// environment has no terrain or the gear cannot carry the vehicle within 10 m of the ground.
/// Bisection on the height (wings level, pitch zero) for the vertical force balance, then
/// `settle_s` seconds of simulation with the parking brake, whose final attitude and position are
/// the start (at rest: the velocity and rates are set to zero).
InitialConditions ground_start(std::shared_ptr<const Vehicle> vehicle, const Environment& env, const GroundStart& g);

/// A point on a runway's centreline of a heightfield's airfield: `distance_m` past the threshold
/// of the runway end `end` ("09" for the low designator of 09/27, "27" for the other), facing
/// along the runway. nullopt if the airfield has no such end.
std::optional<GroundStart> runway_position(const HeightfieldTerrain& field, std::string_view end, double distance_m);

}  // namespace fdm
