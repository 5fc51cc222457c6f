#include "render/scenario_state.h"

#include <cmath>
#include <stdexcept>

#include "fdm/instruments.h"
#include "fdm/scenario.h"
#include "fdm/trajectory.h"
#include "fdm/vehicle_reader.h"

namespace flightsim::render {

fdm::rt::Snapshot snapshot_of(const fdm::Simulation& sim) {
  fdm::rt::Snapshot s;
  const fdm::RigidBodyState& st = sim.state();
  s.step = sim.step_count();
  s.time_s = sim.time_s();
  s.run_state = fdm::rt::RunState::Running;
  for (int i = 0; i < 3; ++i) {
    s.pos_ecef_m[i] = st.pos_ecef_m[i];
    s.vel_body_mps[i] = st.vel_body_mps[i];
    s.omega_body_rps[i] = st.omega_body_rps[i];
  }
  s.att_ecef_wxyz = {st.att_ecef.w(), st.att_ecef.x(), st.att_ecef.y(), st.att_ecef.z()};
  s.sample = fdm::sample(sim);
  s.controls = sim.controls();
  s.instruments = fdm::instrument_data(sim);
  return s;
}

fdm::rt::Snapshot run_scenario_to(const std::filesystem::path& file, double time_s,
                                  std::shared_ptr<const fdm::Terrain> terrain) {
  const fdm::Scenario sc = fdm::load_scenario(file);
  if (!(time_s >= 0.0)) throw std::runtime_error("--at-time must be 0 or more seconds");
  fdm::Environment env = sc.environment();
  env.terrain = std::move(terrain);
  fdm::Simulation sim(fdm::load_vehicle(sc.vehicle_file), env, sc.initial, sc.step_s);
  const auto steps = static_cast<std::uint64_t>(std::llround(time_s / sc.step_s));
  for (std::uint64_t k = 0; k < steps; ++k) sim.step();
  return snapshot_of(sim);
}

}  // namespace flightsim::render
