// The R44's swashplate kept for the next step (RotorSystem::update, docs/performance.md): the
// discrete states hold the step's tilts with their sines and cosines, and a derivative that takes
// them gives, bit for bit, what one that works them out again gives; with other cyclic inputs
// than those kept it works them out again (the same numbers as with nothing kept). EXPECT_EQ on
// doubles: the claim is identity, not closeness.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "fdm/scenario.h"
#include "fdm/simulation.h"
#include "fdm/vehicle_reader.h"

namespace {

// Where the rotor system's kept swashplate starts: the flag 1 followed by two tilts and their
// cosines and sines, to the bit (no other component's states look like this).
std::size_t kept_flag_index(const std::vector<double>& d) {
  for (std::size_t i = 0; i + 6 < d.size(); ++i) {
    if (d[i] == 1.0 && d[i + 1] != 0.0 && d[i + 3] == std::cos(d[i + 1]) && d[i + 4] == std::sin(d[i + 1]) &&
        d[i + 5] == std::cos(d[i + 2]) && d[i + 6] == std::sin(d[i + 2]))
      return i;
  }
  return d.size();
}

void expect_same(const fdm::RigidBodyDerivative& a, const fdm::RigidBodyDerivative& b) {
  EXPECT_EQ(a.att_ecef_dot, b.att_ecef_dot);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.pos_ecef_dot[i], b.pos_ecef_dot[i]);
    EXPECT_EQ(a.vel_body_dot[i], b.vel_body_dot[i]);
    EXPECT_EQ(a.omega_body_dot[i], b.omega_body_dot[i]);
  }
  EXPECT_EQ(a.components_dot, b.components_dot);
}

TEST(RotorSwashplateKept, TheKeptTrigGivesTheDerivativeWorkedOutAfresh) {
  const fdm::Scenario sc = fdm::load_scenario(std::string(FLIGHTSIM_DATA_DIR) + "/scenarios/r44/cruise.xml");
  const auto r44 = fdm::load_vehicle(sc.vehicle_file);
  fdm::Simulation sim(r44, sc.environment(), sc.initial, sc.step_s);
  fdm::Controls held = sc.controls;
  held.pitch = 0.3, held.roll = -0.2;  // both tilts away from zero
  sim.step(held);
  const std::vector<double> kept = sim.discrete_states();
  const std::size_t i = kept_flag_index(kept);
  ASSERT_LT(i, kept.size()) << "no swashplate kept after a step";
  std::vector<double> none = kept;
  none[i] = 0.0;  // nothing kept: the derivative works the trig out itself

  const fdm::Environment env = sc.environment();
  const fdm::RigidBodyState& s = sim.state();
  // The same cyclic as kept: the kept trig is used, and is the trig.
  expect_same(fdm::vehicle_derivative(*r44, env, s, held, kept), fdm::vehicle_derivative(*r44, env, s, held, none));
  // Another cyclic: the kept trig must not be used.
  fdm::Controls moved = held;
  moved.pitch = -0.4;
  moved.roll = 0.1;
  expect_same(fdm::vehicle_derivative(*r44, env, s, moved, kept), fdm::vehicle_derivative(*r44, env, s, moved, none));
  // And a moved cyclic changes the derivative (else the two checks above could not fail).
  EXPECT_NE(fdm::vehicle_derivative(*r44, env, s, moved, none).omega_body_dot,
            fdm::vehicle_derivative(*r44, env, s, held, none).omega_body_dot);
}

}  // namespace
