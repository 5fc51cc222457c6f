#pragma once
// Runs a scenario headless (fixed step, as fast as possible) to a time and returns the state as
// the snapshot a renderer draws, with the given terrain under the vehicle.
#include <filesystem>
#include <memory>

#include "fdm/heightfield_terrain.h"
#include "fdm/rt/snapshot.h"
#include "fdm/scenario.h"
#include "fdm/simulation.h"
#include "fdm/terrain.h"

namespace flightsim::render {

/// The snapshot fields a renderer reads (state, sample, controls, instruments) of a simulation.
fdm::rt::Snapshot snapshot_of(const fdm::Simulation& sim);

/// A vehicle at rest at a point of the scene's terrain: local plane (east, north) [m], height above
/// the ground [m], Euler angles relative to the local NED frame [deg] (tests, benchmarks, views).
fdm::rt::Snapshot placed_snapshot(const fdm::HeightfieldTerrain& terrain, const Eigen::Vector2d& en, double height_m,
                                  double heading_deg, double pitch_deg = 0.0, double roll_deg = 0.0);
/// The same anywhere on the Earth: at a latitude, longitude and height above the ellipsoid.
fdm::rt::Snapshot placed_snapshot(const fdm::Geodetic& where, double heading_deg, double pitch_deg = 0.0,
                                  double roll_deg = 0.0);

fdm::rt::Snapshot run_scenario_to(const std::filesystem::path& scenario, double time_s,
                                  std::shared_ptr<const fdm::Terrain> terrain,
                                  const fdm::ScenarioOptions& options = {});

}  // namespace flightsim::render
