#include "render/scenario_state.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "fdm/instruments.h"
#include "fdm/rotations.h"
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
  s.surfaces = sim.surfaces();
  s.instruments = fdm::instrument_data(sim);
  return s;
}

fdm::rt::Snapshot placed_snapshot(const fdm::HeightfieldTerrain& t, const Eigen::Vector2d& en, double height_m,
                                  double heading_deg, double pitch_deg, double roll_deg) {
  return placed_snapshot(t.geodetic_from_local(en, t.height_at(en) + height_m), heading_deg, pitch_deg, roll_deg);
}

fdm::rt::Snapshot placed_snapshot(const fdm::Geodetic& g, double heading_deg, double pitch_deg, double roll_deg) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  const Eigen::Vector3d r = fdm::Ellipsoid::wgs84().to_ecef(g);
  const Eigen::Matrix3d ned_from_ecef = fdm::Ellipsoid::dcm_ned_from_ecef(g.latitude_rad, g.longitude_rad);
  const fdm::EulerAngles e{roll_deg * kDeg, pitch_deg * kDeg, heading_deg * kDeg};
  // att_ecef: the active rotation body -> ECEF, i.e. T_ecef_from_body = T_ecef_from_ned T_ned_from_body.
  const Eigen::Quaterniond q(ned_from_ecef.transpose() * fdm::dcm_body_from_reference(e).transpose());
  fdm::rt::Snapshot snap;
  snap.pos_ecef_m = {r.x(), r.y(), r.z()};
  snap.att_ecef_wxyz = {q.w(), q.x(), q.y(), q.z()};
  return snap;
}

fdm::rt::Snapshot run_scenario_to(const std::filesystem::path& file, double time_s,
                                  std::shared_ptr<const fdm::Terrain> terrain, const fdm::ScenarioOptions& options) {
  fdm::Scenario sc = fdm::load_scenario(file, options);
  if (!(time_s >= 0.0)) throw std::runtime_error("--at-time must be 0 or more seconds");
  // Flown as `flightsim run` flies it (its loading, trimmed controls and pilot's events), to the
  // time asked for, over the ground the scene draws.
  sc.terrain = std::move(terrain);
  // A scenario written for flat ground at sea level may start under the scene's field and hills:
  // flown through the ground its state diverges (a black picture). Say so instead.
  const double ground_m = sc.terrain->at(sc.initial.position).elevation_m;
  if (sc.initial.position.height_m < ground_m - 0.5)
    throw std::runtime_error(file.string() + ": it starts at " + std::to_string(sc.initial.position.height_m) +
                             " m, below the scene's ground there (" + std::to_string(ground_m) +
                             " m, the default airfield's terrain): start it above that ground to render it");
  sc.duration_s = static_cast<double>(std::llround(time_s / sc.step_s)) * sc.step_s;  // whole steps
  const fdm::Simulation sim = fdm::run_scenario(sc, fdm::load_scenario_vehicle(sc), nullptr);
  const fdm::RigidBodyState& st = sim.state();
  if (!st.pos_ecef_m.allFinite() || !st.vel_body_mps.allFinite() || !st.omega_body_rps.allFinite())
    throw std::runtime_error(file.string() + ": the flight's state is not finite at " + std::to_string(time_s) +
                             " s (it diverged): nothing to render");
  return snapshot_of(sim);
}

}  // namespace flightsim::render
