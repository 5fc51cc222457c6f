#pragma once
// Runs a scenario headless (fixed step, as fast as possible) to a time and returns the state as
// the snapshot a renderer draws, with the given terrain under the vehicle.
#include <filesystem>
#include <memory>

#include "fdm/rt/snapshot.h"
#include "fdm/simulation.h"
#include "fdm/terrain.h"

namespace flightsim::render {

/// The snapshot fields a renderer reads (state, sample, controls, instruments) of a simulation.
fdm::rt::Snapshot snapshot_of(const fdm::Simulation& sim);

fdm::rt::Snapshot run_scenario_to(const std::filesystem::path& scenario, double time_s,
                                  std::shared_ptr<const fdm::Terrain> terrain);

}  // namespace flightsim::render
