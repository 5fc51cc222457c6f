// A reposition through the command queue to a trimmed start in the air (fdm::trim's initial
// conditions, component states included): the C172 then flies level, hands off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fake_clock.h"
#include "fdm/ground_start.h"
#include "fdm/rt/runtime.h"
#include "fdm/trim.h"
#include "fdm/vehicle_reader.h"
#include "support/refdata.h"

namespace {

constexpr double kStep = 0.005;     // the C172's scenarios' step
constexpr double kAltitude = 1500.0;

TEST(TrimmedReposition, TheC172RepositionedToATrimmedStartFliesLevel) {
  const auto c172 = fdm::load_vehicle(std::string(FLIGHTSIM_DATA_DIR) + "/aircraft/c172/aircraft.xml");
  const fdm::Environment env;
  fdm::TrimTarget target;
  target.position = {0.785, 0.1, kAltitude};
  target.heading_rad = 1.0;
  target.tas_mps = 50.0;
  target.climb_mps = 0.0;
  const fdm::TrimResult t = fdm::trim(*c172, env, target);
  ASSERT_TRUE(t.converged) << t.failure;

  // The runtime starts elsewhere (on the ground, engine off) and is sent the trimmed start.
  fdm::InitialConditions parked;
  parked.position = {0.7, 0.0, 200.0};
  fdm::rt::RuntimeConfig cfg;
  cfg.realtime_priority = false;
  cfg.end_step = 2000;  // 10 s after the reposition (its step count goes on from where it was: 0)
  cfg.sample_capacity = 256;
  cfg.sample_every_steps = 20;  // every 0.1 s
  cfg.log = [](std::string_view) {};
  flightsim::test::FakeClock clock;
  fdm::rt::Runtime rt(fdm::Simulation(c172, env, parked, kStep), cfg, &clock);
  rt.set_inputs(t.controls);
  ASSERT_TRUE(rt.send(fdm::rt::Command::reposition(t.initial)));
  rt.start();
  rt.join();

  double lowest = kAltitude, highest = kAltitude;
  int samples = 0;
  while (auto p = rt.next_sample()) {
    lowest = std::min(lowest, p->altitude_m);
    highest = std::max(highest, p->altitude_m);
    ++samples;
  }
  EXPECT_EQ(samples, 100);
  // Tolerance: the trim leaves accelerations of at most max_residual; the fuel burnt in 10 s
  // (some 0.1 kg of 1000) lightens the aircraft by 1e-4 of its weight, an excess lift that
  // climbs it by under 0.5 x 1e-4 g x (10 s)^2 = 0.05 m before the phugoid answers. A quarter
  // metre is five times that (measured: 0.015 m up, nothing down), and a start off trim leaves
  // it at once: a 0.1 degree pitch error at 50 m/s is 0.09 m/s of climb, 0.9 m in 10 s.
  EXPECT_LT(highest - kAltitude, 0.25) << "residual " << t.max_residual;
  EXPECT_LT(kAltitude - lowest, 0.25) << "residual " << t.max_residual;
  const fdm::rt::Snapshot s = rt.snapshot();
  EXPECT_NEAR(s.instruments.true_airspeed_mps, 50.0, 0.5);  // and at its trimmed speed
  EXPECT_EQ(s.instruments.wheels_on_ground, 0);
}

}  // namespace
