// What a step computes once instead of in each derivative (docs/performance.md) gives bit for bit
// what the plain forms give: the step is RK4 (2.32)-(2.36) over the public, pure derivative, and
// the fuel burn's fuel flow alone is the readings' fuel flow. EXPECT_EQ on doubles: the claim is
// identity, not closeness. (That the later stages' position and air, found near the step's start,
// are close to the exact ones is test_step_neighbourhood.cpp's claim.)
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "fdm/scenario.h"
#include "fdm/simulation.h"
#include "fdm/vehicle_reader.h"

namespace {

fdm::Scenario scenario(const std::string& name) { return fdm::load_scenario(std::string(FLIGHTSIM_DATA_DIR) + name); }

fdm::Simulation simulation_of(const fdm::Scenario& sc) {
  return fdm::Simulation(fdm::load_vehicle(sc.vehicle_file), sc.environment(), sc.initial, sc.step_s);
}

void expect_same_state(const fdm::RigidBodyState& a, const fdm::RigidBodyState& b) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.pos_ecef_m[i], b.pos_ecef_m[i]);
    EXPECT_EQ(a.vel_body_mps[i], b.vel_body_mps[i]);
    EXPECT_EQ(a.omega_body_rps[i], b.omega_body_rps[i]);
  }
  EXPECT_EQ(a.att_ecef.coeffs(), b.att_ecef.coeffs());
  ASSERT_EQ(a.components.size(), b.components.size());
  for (Eigen::Index i = 0; i < a.components.size(); ++i) EXPECT_EQ(a.components[i], b.components[i]);
}

// One step by hand from Simulation::derivative, which works out the surfaces' positions itself;
// the stages after the first near the step's start (step_neighbourhood.h).
// The scenarios' actuators are at rest (the surfaces at their commands), so the discrete states
// the derivative reads are the same before and after the step's actuation.
// The first stage reads the conditions the step before worked out at the state it ended at;
// `move` may put the simulation elsewhere before the step by hand, which must not read them.
void expect_step_is_rk4_of_the_derivative(const std::string& name,
                                          void (*move)(fdm::Simulation&) = [](fdm::Simulation&) {}) {
  const fdm::Scenario sc = scenario(name);
  fdm::Simulation sim = simulation_of(sc);
  for (int i = 0; i < 20; ++i) sim.step(sc.controls);  // away from the start
  move(sim);
  const fdm::RigidBodyState s = sim.state();
  const double h = sim.step_s();
  const auto k1 = sim.derivative(s, sc.controls);
  const fdm::StepNeighbourhood near(sim.conditions(sc.controls), sim.environment());
  const auto k2 = sim.derivative(fdm::advance(s, k1, 0.5 * h), sc.controls, near);
  const auto k3 = sim.derivative(fdm::advance(s, k2, 0.5 * h), sc.controls, near);
  const auto k4 = sim.derivative(fdm::advance(s, k3, h), sc.controls, near);
  fdm::RigidBodyState by_hand = fdm::advance(s, fdm::rk4_slope(k1, k2, k3, k4), h);
  by_hand.att_ecef.normalize();
  sim.step(sc.controls);
  expect_same_state(sim.state(), by_hand);
}

TEST(StepCaches, TheC172StepIsRk4OfTheDerivative) { expect_step_is_rk4_of_the_derivative("/scenarios/c172/cruise.xml"); }
TEST(StepCaches, TheC172OnTheRunwayStepIsRk4OfTheDerivative) {
  expect_step_is_rk4_of_the_derivative("/scenarios/c172/runway.xml");
}
TEST(StepCaches, TheR44StepIsRk4OfTheDerivative) { expect_step_is_rk4_of_the_derivative("/scenarios/r44/cruise.xml"); }

// A state put in between two steps: the step starts from its own conditions, not the kept ones.
void climb_ten_metres(fdm::Simulation& sim) {
  fdm::RigidBodyState s = sim.state();
  s.pos_ecef_m *= 1.0 + 10.0 / s.pos_ecef_m.norm();
  s.vel_body_mps.x() += 3.0;
  sim.set_state(s);
}
TEST(StepCaches, AfterSetStateTheStepIsRk4OfTheDerivative) {
  expect_step_is_rk4_of_the_derivative("/scenarios/c172/cruise.xml", climb_ten_metres);
  expect_step_is_rk4_of_the_derivative("/scenarios/r44/cruise.xml", climb_ten_metres);
}
TEST(StepCaches, AfterRewindAndRestoreTheStepIsRk4OfTheDerivative) {
  auto rewind = [](fdm::Simulation& sim) {
    fdm::RigidBodyState s = sim.state();
    s.omega_body_rps.y() += 0.05;
    sim.rewind_to(s, sim.step_count());
  };
  auto restore = [](fdm::Simulation& sim) {
    fdm::RigidBodyState s = sim.state();
    s.vel_body_mps.z() -= 2.0;
    const std::vector<double> discrete = sim.discrete_states(), fuel = sim.fuel_kg();
    sim.restore(s, sim.step_count(), discrete, fuel, sim.controls());
  };
  auto reposition = [](fdm::Simulation& sim) {
    fdm::InitialConditions ic = sim.initial_conditions();
    ic.position.height_m += 50.0;
    sim.reposition(ic);
  };
  for (const char* name : {"/scenarios/c172/cruise.xml", "/scenarios/r44/cruise.xml"}) {
    expect_step_is_rk4_of_the_derivative(name, rewind);
    expect_step_is_rk4_of_the_derivative(name, restore);
    expect_step_is_rk4_of_the_derivative(name, reposition);
  }
}

// The fuel flow alone against the readings, at throttle settings across the range, with the
// engine running and stopped (the R44's governor engages only above a grip setting).
void expect_fuel_flow_is_the_readings(const std::string& name) {
  const fdm::Scenario sc = scenario(name);
  fdm::Simulation sim = simulation_of(sc);
  int burning = 0;
  for (const double throttle : {0.0, 0.05, 0.3, 0.7, 1.0}) {
    for (const int magnetos : {3, 0}) {
      fdm::Controls c = sc.controls;
      c.throttle = throttle;
      c.magnetos = magnetos;
      for (int i = 0; i < 5; ++i) sim.step(c);
      const fdm::FlightConditions after = sim.conditions(c);
      const double alone = sim.vehicle().fuel_flow_kg_s(after, sim.state().components, sim.discrete_states());
      const double read = sim.vehicle().read(after, sim.state().components, sim.discrete_states()).fuel_flow_kg_s;
      EXPECT_EQ(alone, read) << name << ", throttle " << throttle << ", magnetos " << magnetos;
      burning += read > 0.0 ? 1 : 0;
    }
  }
  EXPECT_GT(burning, 0) << "the comparison saw no fuel flow at all";
}

TEST(StepCaches, TheC172FuelFlowAloneIsTheReadings) { expect_fuel_flow_is_the_readings("/scenarios/c172/cruise.xml"); }
TEST(StepCaches, TheR44FuelFlowAloneIsTheReadings) { expect_fuel_flow_is_the_readings("/scenarios/r44/cruise.xml"); }

}  // namespace
