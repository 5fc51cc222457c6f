// The Cessna issue's energy check: in a glide with no engine and no friction, the total energy of
// the aircraft (kinetic, of translation and rotation, plus gravitational potential) changes only
// by the work of the aerodynamic forces and moments. The propeller is taken off (its shaft would be
// a second store of energy, driven by the air), and the Earth is round, still and without J2, so
// that gravity is the potential -GM/r.
#include <cmath>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "fdm/flight_conditions.h"
#include "fdm/simulation.h"
#include "fdm/trim.h"
#include "fdm/vehicle_reader.h"
#include "support/refdata.h"

namespace {

// The C172 without its <propulsion>: a glider with the same airframe, gear and mass.
std::shared_ptr<const fdm::Vehicle> c172_glider() {
  const auto file = flightsim::test::data_dir() / "aircraft/c172/aircraft.xml";
  std::ifstream in(file);
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Cut the section out by hand: std::regex recurses per character and overflows the stack on a
  // 30 kB file under AddressSanitizer.
  const std::string open = "<propulsion>", close = "</propulsion>";
  const std::size_t from = xml.find(open), to = xml.find(close);
  EXPECT_NE(from, std::string::npos);
  EXPECT_NE(to, std::string::npos);
  std::string glider = xml;
  glider.erase(from, to + close.size() - from);
  return fdm::parse_vehicle(glider, file);
}

fdm::Environment still_round_earth() {
  fdm::Environment env;
  env.earth = fdm::EarthModel::make(fdm::EarthKind::RoundNonRotating);
  env.terrain = nullptr;
  return env;
}

// Kinetic energy 1/2 x' M x of the generalized velocity x = (v_origin, omega) with the generalized
// mass matrix of (2.24), and the potential of the centre of mass.
double total_energy_J(const fdm::Simulation& sim) {
  const fdm::RigidBodyState& s = sim.state();
  const fdm::MassProperties& m = sim.mass();
  Eigen::Matrix<double, 6, 1> x;
  x << s.vel_body_mps, s.omega_body_rps;
  const double kinetic = 0.5 * x.dot(fdm::generalized_mass_matrix(m.mass_kg, m.first_moment_kgm, m.inertia_kgm2) * x);
  const Eigen::Vector3d cg_ecef_m = s.pos_ecef_m + s.att_ecef * m.cm_body_m();
  return kinetic - sim.environment().earth.gm_m3ps2 * m.mass_kg / cg_ecef_m.norm();
}

// The power of the air on the aircraft: F . v_origin + M_origin . omega (both about the body origin).
double aerodynamic_power_W(const fdm::Simulation& sim) {
  const fdm::RigidBodyState& s = sim.state();
  const fdm::FlightConditions c = fdm::flight_conditions(s, sim.environment(), sim.controls());
  fdm::ComponentStates unused_dot;
  const fdm::ForcesMoments f = sim.vehicle().forces(c, s.components, sim.discrete_states(), unused_dot);
  return f.force_body_N.dot(s.vel_body_mps) + f.moment_body_Nm.dot(s.omega_body_rps);
}

TEST(C172Energy, AGlideLosesTotalEnergyOnlyToTheWorkOfTheAir) {
  const auto glider = c172_glider();
  const fdm::Environment env = still_round_earth();
  fdm::TrimTarget t;
  t.position.height_m = 1500.0;
  t.tas_mps = 36.0;   // about 68 KTAS: near the best-glide speed (65 KIAS)
  t.throttle = 0.0;   // no engine: the climb (a descent) is solved
  const fdm::TrimResult r = fdm::trim(*glider, env, t);
  ASSERT_TRUE(r.converged) << r.failure;
  fdm::Simulation sim(glider, env, r.initial, 0.01);
  sim.step(r.controls);  // the controls of the trim are those of every step

  const double e0 = total_energy_J(sim);
  double work_J = 0.0, p_prev = aerodynamic_power_W(sim), max_power_W = -1e300;
  const int steps = 6000;  // 60 s
  for (int i = 0; i < steps; ++i) {
    sim.step(r.controls);
    const double p = aerodynamic_power_W(sim);
    work_J += 0.5 * (p_prev + p) * sim.step_s();  // trapezoid rule
    max_power_W = std::max(max_power_W, p);
    p_prev = p;
  }
  const double e1 = total_energy_J(sim);
  // The air only takes energy away (drag).
  EXPECT_LT(max_power_W, 0.0);
  EXPECT_LT(work_J, -1e6);  // about 40 kW for 60 s
  // The balance. Its error is the trapezoid rule's, T dt^2 max|P''| / 12: the glide is steady but
  // for a slow phugoid (period ~30 s, power varying by under 10 %), so |P''| < 0.1 |P| (2 pi / 30 s)^2
  // and the error is below 4e-8 of the work; RK4's own is O(dt^4), smaller. 1e-6 of the work is
  // 25 times the bound, and a missing term of any size that matters (the rotation's energy is
  // ~1e-5 of it, gravity taken at the origin instead of the centre ~1e-9) would show.
  EXPECT_NEAR(e1 - e0, work_J, 1e-6 * std::abs(work_J)) << "energy change " << e1 - e0 << " J, work " << work_J << " J";
  // Steady glide: the power taken by the air is the weight times the sink rate, within 1 %.
  const double climb_mps = (sim.state().att_ecef * sim.state().vel_body_mps).dot(sim.state().pos_ecef_m.normalized());
  const double weight_N = sim.mass().mass_kg * env.earth.gm_m3ps2 / sim.state().pos_ecef_m.squaredNorm();
  EXPECT_NEAR(-p_prev / (weight_N * -climb_mps), 1.0, 0.01);
}

}  // namespace
