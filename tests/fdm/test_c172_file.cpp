// Smoke test of data/aircraft/c172/aircraft.xml, the Cessna 172P built from the JSBSim c172p
// reference data: it loads, its mass and centre of mass are those intended, it stands still on
// its gear, and the engine and propeller run up to a plausible static rpm.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "fdm/piston_engine.h"
#include "fdm/simulation.h"
#include "fdm/vehicle_reader.h"
#include "support/refdata.h"

namespace {

using Eigen::Vector3d;

constexpr double kLb = 0.45359237;  // kg
constexpr double kIn = 0.0254;      // m
constexpr double kStep = 0.002;     // s

std::shared_ptr<const fdm::Vehicle> c172() {
  return fdm::load_vehicle(flightsim::test::data_dir() / "aircraft" / "c172" / "aircraft.xml");
}

fdm::Environment flat_ground() {
  fdm::Environment env;
  env.earth = fdm::EarthModel::make(fdm::EarthKind::Wgs84NonRotating);
  env.terrain = std::make_shared<fdm::FlatTerrain>(0.0);
  return env;
}

// On the equator, a few centimetres above the ground near the resting attitude (the body origin,
// the empty CG, is ~1.3 m above the contact points), as in test_landing_gear.cpp.
fdm::InitialConditions standing() {
  fdm::InitialConditions ic;
  ic.position = {0.0, 0.0, 1.33};
  ic.attitude.pitch_rad = 0.037;
  return ic;
}

void run(fdm::Simulation& sim, double seconds, const fdm::Controls& c) {
  const auto n = static_cast<int>(std::lround(seconds / sim.step_s()));
  for (int i = 0; i < n; ++i) sim.step(c);
}

TEST(C172File, MassAndCentreOfMassAreThoseIntended) {
  const auto v = c172();
  // Intended: empty 1500 lb + pilot 180 lb + fuel 2 x 100 lb (JSBSim c172p defaults).
  const double intended = (1500.0 + 180.0 + 200.0) * kLb;
  EXPECT_NEAR(v->mass().mass_kg, intended, 0.01 * intended);
  // 172P CG envelope (POH, normal category, below 1950 lb): 35.0 to 47.3 in aft of the datum; the
  // JSBSim structural x is taken as the Cessna datum (its empty CG, 41 in, is a typical 172 figure).
  // Body x = -(x_s - 41 in), so x_s = 41 in - x_b.
  const Vector3d cg = v->mass().cm_body_m();
  const double x_station_in = 41.0 - cg.x() / kIn;
  EXPECT_GE(x_station_in, 35.0);
  EXPECT_LE(x_station_in, 47.3);
  EXPECT_NEAR(x_station_in, 42.12, 0.01);  // (1500*41 + 180*36 + 200*56) / 1880
  EXPECT_NEAR(cg.y() / kIn, -180.0 * 14.0 / 1880.0, 0.01);  // the pilot sits left
  ASSERT_TRUE(v->limits().max_load_factor.has_value());
  EXPECT_DOUBLE_EQ(*v->limits().max_load_factor, 3.8);
  ASSERT_TRUE(v->limits().min_load_factor.has_value());
  EXPECT_DOUBLE_EQ(*v->limits().min_load_factor, -1.52);
}

TEST(C172File, StandsStillOnFlatGroundWithTheParkingBrake) {
  fdm::Simulation sim(c172(), flat_ground(), standing(), kStep);
  fdm::Controls c;  // engine off (not running, 0 rpm)
  c.parking_brake = true;
  c.throttle = 0.0;
  run(sim, 5.0, c);
  // At rest in still air with the propeller stopped, every non-gravitational force is a strut's
  // (the aerodynamic ones vanish at zero airspeed and rates), so the vehicle's force sum is the
  // sum of the strut forces.
  const fdm::FlightConditions fc = sim.conditions();
  fdm::ComponentStates x_dot;
  const fdm::ForcesMoments f = sim.vehicle().forces(fc, sim.state().components, sim.discrete_states(), x_dot);
  const double weight = sim.vehicle().mass().mass_kg * sim.environment().earth.gravitation_ecef(sim.state().pos_ecef_m).norm();
  const Vector3d f_ned = fc.T_body_from_ned.transpose() * f.force_body_N;
  EXPECT_NEAR(-f_ned.z(), weight, 0.01 * weight);
  EXPECT_LT(std::hypot(f_ned.x(), f_ned.y()), 0.01 * weight);
  EXPECT_LT(sim.state().vel_body_mps.norm(), 1e-3);
  EXPECT_LT(sim.state().omega_body_rps.norm(), 1e-3);
  const Vector3d settled = sim.state().pos_ecef_m;
  run(sim, 1.0, c);
  EXPECT_LT((sim.state().pos_ecef_m - settled).norm(), 1e-3);
}

TEST(C172File, StaticFullThrottleRpmOnTheGround) {
  fdm::Simulation sim(c172(), flat_ground(), standing(), kStep);
  fdm::Controls c;
  c.parking_brake = true;
  c.mixture = 1.0;  // full rich, as the handbook's run-up and take-off are flown
  c.throttle = 0.1;
  c.starter = true;
  int steps = 0;
  // The engine is the last component; the flight controls' actuator states follow the components'.
  const std::size_t engine_state =
      sim.vehicle().discrete_state_count() - sim.vehicle().flight_controls().state_count() - 1;
  while (sim.discrete_states()[engine_state] == 0.0 && steps < 5000) {
    sim.step(c);
    ++steps;
  }
  ASSERT_EQ(sim.discrete_states()[engine_state], 1.0) << "the engine did not catch";
  c.starter = false;
  c.throttle = 1.0;
  run(sim, 20.0, c);
  const double rpm = sim.state().components[0] * 60.0 / (2.0 * 3.14159265358979323846);
  EXPECT_GE(rpm, 2250.0);  // the Cessna issue's static full-throttle rpm, 2250 to 2400
  EXPECT_LE(rpm, 2400.0);
  EXPECT_LT(sim.state().vel_body_mps.norm(), 0.05);  // the parking brake holds it
}

}  // namespace
