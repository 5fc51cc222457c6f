// The IO-320 driving the 75 in propeller as one component (fdm/propulsion_unit.h): the shaft
// speed integrated with the rigid body, the engine started and stopped once per step, and the
// thrust, torque reaction and gyroscopic moment on the airframe.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "fdm/propulsion_unit.h"
#include "fdm/simulation.h"
#include "support/c172_propulsion.h"

namespace {

using flightsim::test::rad_s;

fdm::PropulsionUnitParameters c172_unit(double omega0, bool running) {
  fdm::PropulsionUnitParameters p;
  p.hub_body_m = {1.5, 0.0, 0.2};
  p.shaft_inertia_kgm2 = 1.67;      // test values of the right size for a 75 in propeller and its engine
  p.propeller_inertia_kgm2 = 1.4;
  p.catch_omega_rad_s = rad_s(300.0);
  p.stall_omega_rad_s = rad_s(200.0);
  p.initial_omega_rad_s = omega0;
  p.initially_running = running;
  return p;
}

// A very heavy body held still by its own inertia: the propeller runs up as on a test stand.
std::shared_ptr<const fdm::Vehicle> stand(double omega0, bool running) {
  fdm::MassElement e;
  e.name = "test stand";
  e.mass_kg = 1.0e9;
  e.inertia_cm_kgm2 = fdm::inertia_tensor(1e12, 1e12, 1e12, 0, 0, 0);
  std::vector<std::unique_ptr<fdm::ForceModel>> m;
  m.push_back(std::make_unique<fdm::PropulsionUnit>(fdm::PistonEngine(flightsim::test::io320_parameters()),
                                                    flightsim::test::prop_75in2f(), c172_unit(omega0, running)));
  return std::make_shared<const fdm::Vehicle>("stand", std::vector<fdm::MassElement>{e}, std::move(m));
}

// The stand stays where it is: a non-rotating Earth without gravitation, at sea level, in still
// air (otherwise it would fall into ever denser air and the engine would see another mixture).
fdm::Simulation on_the_ground(std::shared_ptr<const fdm::Vehicle> v) {
  fdm::InitialConditions ic;  // 0 N 0 E, sea level, at rest
  fdm::Environment env;
  env.earth = fdm::EarthModel::make(fdm::EarthKind::Wgs84NonRotating);
  env.earth.gm_m3ps2 = 0.0;
  env.earth.j2 = 0.0;
  return fdm::Simulation(std::move(v), env, ic, 0.01);
}

fdm::Controls full_throttle() {
  fdm::Controls c;
  c.throttle = 1.0;
  c.mixture = fdm::PistonEngine::best_power_mixture(fdm::Atmosphere().at_geometric(0.0).density_kg_m3);
  return c;
}

TEST(PropulsionUnit, RunsUpToTheStaticRpmWhereEngineAndPropellerTorquesBalance) {
  // The shaft state must settle where Q_engine = Q_propeller, found independently by bisection on
  // the two classes; after 30 s (time constant J / (dQ/domega) of a second or two) to 0.1 rpm.
  fdm::Simulation sim = on_the_ground(stand(rad_s(1000.0), true));
  const fdm::Controls c = full_throttle();
  for (int i = 0; i < 3000; ++i) sim.step(c);
  const fdm::PistonEngine engine(flightsim::test::io320_parameters());
  const fdm::FixedPitchPropeller prop = flightsim::test::prop_75in2f();
  const fdm::AtmosphereState air = fdm::Atmosphere().at_geometric(0.0);
  fdm::PistonEngineInputs in;
  in.throttle = 1.0;
  in.mixture = c.mixture;
  in.running = true;
  const double static_rpm = flightsim::test::bisect(
      [&](double r) { return engine.evaluate(in, rad_s(r), air).shaft_torque_Nm - prop.evaluate(rad_s(r), 0.0, air).torque_Nm; },
      1000.0, 3000.0);
  const double rpm = sim.state().components[0] * 60.0 / (2.0 * 3.14159265358979323846);
  EXPECT_NEAR(rpm, static_rpm, 0.1);
  EXPECT_GE(rpm, 2250.0);  // the Cessna issue's static full-throttle rpm, 2250 to 2400
  EXPECT_LE(rpm, 2400.0);
  EXPECT_EQ(sim.discrete_states()[0], 1.0);
}

TEST(PropulsionUnit, ThrustForwardTorqueReactionRollsLeftAndPitchUpYawsRight) {
  // A propeller turning clockwise seen from behind: the engine torque's reaction rolls the
  // airframe left (negative L); with a pitch-up rate the gyroscopic moment -q x H yaws it right
  // (positive N), as pilots of such aircraft know.
  fdm::Simulation sim = on_the_ground(stand(rad_s(2300.0), true));
  fdm::RigidBodyState s = sim.state();
  s.omega_body_rps = {0.0, 0.5, 0.0};
  const fdm::FlightConditions c = fdm::flight_conditions(s, sim.environment(), full_throttle());
  fdm::ComponentStates x_dot;
  const fdm::ForcesMoments f = sim.vehicle().forces(c, s.components, sim.discrete_states(), x_dot);
  EXPECT_GT(f.force_body_N.x(), 1000.0);  // hundreds of lbf of static thrust
  EXPECT_LT(f.moment_body_Nm.x(), 0.0);
  EXPECT_GT(f.moment_body_Nm.z(), 0.0);
  // Gyroscopic size: q J_prop omega = 0.5 * 1.4 * 2300 rpm, plus r x F of a thrust on the axis (no yaw).
  EXPECT_NEAR(f.moment_body_Nm.z(), 0.5 * 1.4 * rad_s(2300.0), 1e-9);
}

TEST(PropulsionUnit, MixtureCutOffStopsTheEngineAndTheShaftWindsDown) {
  fdm::Simulation sim = on_the_ground(stand(rad_s(2300.0), true));
  fdm::Controls c = full_throttle();
  c.mixture = 0.0;
  sim.step(c);
  EXPECT_EQ(sim.discrete_states()[0], 0.0);  // stopped once per step, at the step's end
  for (int i = 0; i < 3000; ++i) sim.step(c);
  EXPECT_LT(sim.state().components[0], rad_s(200.0));
  EXPECT_EQ(sim.discrete_states()[0], 0.0);
}

TEST(PropulsionUnit, TheStarterCranksTheEngineUntilItCatches) {
  fdm::Simulation sim = on_the_ground(stand(0.0, false));
  fdm::Controls c = full_throttle();
  c.throttle = 0.1;
  c.starter = true;
  int steps = 0;
  while (sim.discrete_states()[0] == 0.0 && steps < 1000) {
    sim.step(c);
    ++steps;
  }
  EXPECT_LT(steps, 1000) << "did not catch in 10 s";
  EXPECT_GT(sim.state().components[0], rad_s(300.0));  // the catch speed
  c.starter = false;
  for (int i = 0; i < 2000; ++i) sim.step(c);
  EXPECT_EQ(sim.discrete_states()[0], 1.0);  // it keeps running on its own at idle throttle
  EXPECT_GT(sim.state().components[0], rad_s(300.0));
}

TEST(PropulsionUnit, MagnetosOffStopsIt) {
  fdm::Simulation sim = on_the_ground(stand(rad_s(2300.0), true));
  fdm::Controls c = full_throttle();
  c.magnetos = 0;
  sim.step(c);
  EXPECT_EQ(sim.discrete_states()[0], 0.0);
}

}  // namespace
