// The Runtime's thread driven by a FakeClock: every sleep returns at once exactly on its
// deadline, so a run is instant and its timing is exact. Commands, inputs and stalls are
// injected by the clock's hook at known wake-up times, on the FDM thread itself, so what each
// step sees is known to the step and the results can be compared bit for bit with an offline
// Simulation doing the same thing.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <future>
#include <memory>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include "fake_clock.h"
#include "fdm/rt/runtime.h"
#include "fdm/scenario.h"
#include "fdm/vehicle_reader.h"
#include "support/refdata.h"
#include "test_bodies.h"

namespace {

using flightsim::test::FakeClock;
using flightsim::test::kMs;
using fdm::rt::Command;
using fdm::rt::RunState;
using fdm::rt::Runtime;
using fdm::rt::Snapshot;

using flightsim::test::environment;
using flightsim::test::kDeg;
using flightsim::test::kStep;
using flightsim::test::simulation;
using flightsim::test::start_ic;
constexpr std::int64_t kStart = 7'000 * kMs;  // an arbitrary origin of the fake clock
constexpr std::int64_t kRunaway = 1'000'000 * kMs;  // a hook that sees this much time shuts down

// A force that follows the pilot's pitch input, so the trajectory records which inputs each
// step used.
class PitchPushes final : public fdm::ForceModel {
 public:
  fdm::ForcesMoments compute(const fdm::FlightConditions& c) const override {
    fdm::ForcesMoments f;
    f.force_body_N.x() = 20.0 * c.controls.pitch;
    f.moment_body_Nm.y() = 0.01 * c.controls.pitch;
    if (c.controls.throttle > 0.5) f.force_body_N.z() = std::numeric_limits<double>::quiet_NaN();
    return f;
  }
};
class ConstantThrust final : public fdm::ForceModel {
 public:
  fdm::ForcesMoments compute(const fdm::FlightConditions&) const override {
    fdm::ForcesMoments f;
    f.force_body_N.x() = 15.0;
    return f;
  }
};

std::shared_ptr<const fdm::Vehicle> vehicle(std::string name, double mass_kg, std::unique_ptr<fdm::ForceModel> model) {
  std::vector<std::unique_ptr<fdm::ForceModel>> models;
  models.push_back(std::move(model));
  return flightsim::test::vehicle(std::move(name), mass_kg, std::move(models));
}
std::shared_ptr<const fdm::Vehicle> pitch_vehicle() { return vehicle("pitch pushes", 2.0, std::make_unique<PitchPushes>()); }

fdm::InitialConditions elsewhere_ic() {
  fdm::InitialConditions ic = start_ic();
  ic.position = {-33.9 * kDeg, 18.6 * kDeg, 1500.0};
  ic.vel_ned_mps = {0.0, 80.0, 0.0};
  return ic;
}

fdm::rt::RuntimeConfig config(std::uint64_t end_step) {
  fdm::rt::RuntimeConfig c;
  c.realtime_priority = false;
  c.max_sleep_s = kStep;  // every wake-up is then on a step deadline (a multiple of 10 ms)
  c.end_step = end_step;  // a fake-clock run must end by itself
  c.log = [](std::string_view) {};
  return c;
}

fdm::Controls pitch(double p) {
  fdm::Controls c;
  c.pitch = p;
  return c;
}

bool same_state(const fdm::RigidBodyState& a, const fdm::RigidBodyState& b) {
  return std::memcmp(a.pos_ecef_m.data(), b.pos_ecef_m.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(a.vel_body_mps.data(), b.vel_body_mps.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(a.omega_body_rps.data(), b.omega_body_rps.data(), 3 * sizeof(double)) == 0 &&
         std::memcmp(a.att_ecef.coeffs().data(), b.att_ecef.coeffs().data(), 4 * sizeof(double)) == 0;
}

// What the hook saw at each wake-up: the time (ms since kStart) and the published step.
struct Seen {
  std::int64_t t_ms;
  std::uint64_t step;
  RunState state;
};

// ---------------------------------------------------------------------------------------------

TEST(RuntimeFakeClock, ScenarioIsBitIdenticalToTheOfflineRunAndTelemetryIsExact) {
  fdm::Scenario sc = fdm::load_scenario(flightsim::test::data_dir() / "scenarios/nasa/atmos_03.xml");
  const auto v = fdm::load_vehicle(sc.vehicle_file);
  constexpr std::uint64_t kEnd = 300;
  sc.duration_s = static_cast<double>(kEnd) * sc.step_s;
  std::vector<fdm::TrajectoryPoint> offline;
  const fdm::Simulation final_offline = fdm::run_scenario(sc, v, [&](const fdm::TrajectoryPoint& p) { offline.push_back(p); });

  for (const bool stall : {false, true}) {
    SCOPED_TRACE(stall ? "with a 200 ms stall" : "no stall");
    // The stall: the wake-up due at 1.00 s comes 200 ms late. 21 steps are then due (1.00 to
    // 1.20 s); the bound (max_lag_s 0.05 = 5 steps) runs 5 back to back and drops 16.
    FakeClock clock(kStart, [&, done = false](std::int64_t wake) mutable {
      if (stall && !done && wake >= kStart + 1000 * kMs) {
        done = true;
        return wake + 200 * kMs;
      }
      return wake;
    });
    fdm::rt::RuntimeConfig cfg = config(kEnd);
    cfg.sample_capacity = kEnd / 10;  // exactly enough: nothing is read until the end
    cfg.sample_every_steps = 10;
    Runtime rt(fdm::Simulation(v, sc.environment(), sc.initial, sc.step_s), cfg, &clock);
    rt.start();
    rt.join();

    std::vector<fdm::TrajectoryPoint> online;
    while (auto p = rt.next_sample()) online.push_back(*p);
    ASSERT_EQ(online.size(), kEnd / 10);
    for (std::size_t i = 0; i < online.size(); ++i)
      EXPECT_EQ(std::memcmp(&online[i], &offline[i + 1], sizeof(fdm::TrajectoryPoint)), 0) << "sample " << i;
    EXPECT_TRUE(same_state(rt.simulation().state(), final_offline.state()));

    const Snapshot s = rt.snapshot();
    EXPECT_EQ(s.run_state, RunState::Stopped);
    EXPECT_EQ(s.step, kEnd);
    const fdm::rt::Telemetry& t = s.telemetry;
    EXPECT_EQ(t.sample_overruns, 0u);
    EXPECT_EQ(t.dropped_steps, stall ? 16u : 0u);
    EXPECT_EQ(t.catch_up_steps, stall ? 4u : 0u);
    EXPECT_EQ(t.cycles, stall ? kEnd - 4 : kEnd);
    EXPECT_EQ(t.lateness_max_ns, stall ? 200 * kMs : 0);  // the histogram's max is exact
    EXPECT_LE(t.lateness_p99_ns, 2);  // all other wake-ups on time: 0 ns, reported as its bin (< 2 ns)
    EXPECT_EQ(t.step_compute_max_ns, 0);  // fake time does not pass during a step
  }
}

TEST(RuntimeFakeClock, InputsAreUsedByTheNextStepInOrder) {
  // The hook sets new inputs at every wake-up: the step run at wake-up n (n = 0, 1, ...) must
  // use the inputs numbered n, exactly. The force follows the inputs, so the trajectory is a
  // record of them; the offline run with the same sequence must match it bit for bit.
  constexpr std::uint64_t kEnd = 200;
  auto inputs_at = [](std::int64_t n) { return pitch(static_cast<double>(n % 37) / 36.0 - 0.5); };
  Runtime* target = nullptr;
  FakeClock clock(kStart, [&](std::int64_t wake) {
    target->set_inputs(inputs_at((wake - kStart) / (10 * kMs)));
    return wake;
  });
  Runtime rt(simulation(pitch_vehicle()), config(kEnd), &clock);
  target = &rt;
  rt.set_inputs(inputs_at(0));
  rt.start();
  rt.join();

  fdm::Simulation offline = simulation(pitch_vehicle());
  for (std::uint64_t n = 0; n < kEnd; ++n) offline.step(inputs_at(static_cast<std::int64_t>(n)));
  EXPECT_TRUE(same_state(rt.simulation().state(), offline.state()));
  EXPECT_EQ(rt.simulation().controls().pitch, inputs_at(kEnd - 1).pitch);
  // And the inputs mattered: one set held throughout gives another trajectory.
  fdm::Simulation held = simulation(pitch_vehicle());
  for (std::uint64_t n = 0; n < kEnd; ++n) held.step(inputs_at(0));
  EXPECT_FALSE(same_state(held.state(), offline.state()));
}

TEST(RuntimeFakeClock, PauseStopsStepsAndResumeDoesNotCatchUp) {
  constexpr std::uint64_t kEnd = 300;
  Runtime* target = nullptr;
  std::vector<Seen> seen;  // written by the FDM thread, read after join
  FakeClock clock(kStart, [&](std::int64_t wake) {
    const std::int64_t t = (wake - kStart) / kMs;
    if (t == 1000) target->send(Command::pause());
    if (t == 2000) target->send(Command::resume());
    if (wake - kStart > kRunaway) target->send(Command::shutdown());
    const Snapshot s = target->snapshot();
    seen.push_back({t, s.step, s.run_state});
    return wake;
  });
  Runtime rt(simulation(pitch_vehicle()), config(kEnd), &clock);
  target = &rt;
  rt.start();
  rt.join();

  ASSERT_FALSE(seen.empty());
  ASSERT_LT(seen.back().t_ms, kRunaway / kMs);
  int paused_wakeups = 0;
  for (const Seen& s : seen) {
    SCOPED_TRACE(s.t_ms);
    // Steps run at 0, 10, ..., 990 ms (100), none from the pause at 1.00 s to the resume at
    // 2.00 s, then one per 10 ms from 2.00 s again: no burst for the second spent paused.
    if (s.t_ms <= 1000) {
      EXPECT_EQ(s.step, static_cast<std::uint64_t>(s.t_ms / 10));
    } else if (s.t_ms <= 2000) {
      EXPECT_EQ(s.step, 100u);
      EXPECT_EQ(s.state, RunState::Paused);
      ++paused_wakeups;
    } else {
      EXPECT_EQ(s.step, static_cast<std::uint64_t>(100 + (s.t_ms - 2000) / 10));
    }
  }
  EXPECT_EQ(paused_wakeups, 100);  // one per max_sleep_s while paused
  const fdm::rt::Telemetry t = rt.snapshot().telemetry;
  EXPECT_EQ(t.dropped_steps, 0u);
  EXPECT_EQ(t.catch_up_steps, 0u);
  EXPECT_EQ(t.lateness_max_ns, 0);
  // Pausing changes when the steps run, not what they compute.
  fdm::Simulation offline = simulation(pitch_vehicle());
  for (std::uint64_t n = 0; n < kEnd; ++n) offline.step();
  EXPECT_TRUE(same_state(rt.simulation().state(), offline.state()));
}

TEST(RuntimeFakeClock, RepositionResetAndChangeOfAircraftTakeEffectAtTheNextStep) {
  // 100 steps from the start; a reposition; 50 steps; a change of aircraft; 30 steps; a reset
  // (back to the repositioned start, step 0, with the new aircraft); then steps to the end.
  // end_step counts from the last reset: 200 is not reached before it (180 steps).
  constexpr std::uint64_t kEnd = 200;
  const auto first = pitch_vehicle();
  const auto second = vehicle("constant thrust", 3.0, std::make_unique<ConstantThrust>());
  Runtime* target = nullptr;
  std::vector<Seen> seen;
  FakeClock clock(kStart, [&](std::int64_t wake) {
    const std::int64_t t = (wake - kStart) / kMs;
    if (t == 1000) target->send(Command::reposition(elsewhere_ic()));
    if (t == 1500) target->send(Command::change_vehicle(second));
    if (t == 1800) target->send(Command::reset());
    if (wake - kStart > kRunaway) target->send(Command::shutdown());
    const Snapshot s = target->snapshot();
    seen.push_back({t, s.step, s.run_state});
    return wake;
  });
  Runtime rt(simulation(first), config(kEnd), &clock);
  target = &rt;
  rt.start();
  rt.join();

  // The same sequence offline, command by command at the same step boundaries.
  fdm::Simulation offline = simulation(first);
  for (int i = 0; i < 100; ++i) offline.step();
  offline.reposition(elsewhere_ic());
  for (int i = 0; i < 50; ++i) offline.step();
  offline.change_vehicle(second);
  for (int i = 0; i < 30; ++i) offline.step();
  offline.reset();
  for (std::uint64_t i = 0; i < kEnd; ++i) offline.step();
  EXPECT_TRUE(same_state(rt.simulation().state(), offline.state()));
  EXPECT_EQ(rt.simulation().vehicle().name(), "constant thrust");
  EXPECT_EQ(rt.simulation().step_count(), kEnd);

  // The step count as the commands came: on through the reposition and the change, back to 0
  // at the reset (the first step after it is seen at 1.81 s).
  for (const Seen& s : seen) {
    SCOPED_TRACE(s.t_ms);
    if (s.t_ms <= 1800)
      EXPECT_EQ(s.step, static_cast<std::uint64_t>(s.t_ms / 10));
    else
      EXPECT_EQ(s.step, static_cast<std::uint64_t>((s.t_ms - 1800) / 10));
  }
  // The reset went back to where the reposition put it, not to the first initial conditions.
  fdm::Simulation original_start = simulation(second);
  for (std::uint64_t i = 0; i < kEnd; ++i) original_start.step();
  EXPECT_FALSE(same_state(original_start.state(), offline.state()));
}

TEST(RuntimeFakeClock, FaultAtAKnownStepAndResetClearsIt) {
  // Throttle 1 (NaN force) from the wake-up at 0.50 s: step 51 fails, step 50 is the last good
  // one. At 0.70 s the inputs are good again and a reset is sent. end_step (counted from the
  // reset) is beyond the 51 steps before the fault.
  constexpr std::uint64_t kEnd = 100;
  Runtime* target = nullptr;
  Snapshot at_fault{};
  bool fault_seen = false;
  FakeClock clock(kStart, [&](std::int64_t wake) {
    const std::int64_t t = (wake - kStart) / kMs;
    if (t == 500) {
      fdm::Controls c;
      c.throttle = 1.0;
      target->set_inputs(c);
    }
    if (t == 700) {
      at_fault = target->snapshot();
      fault_seen = true;
      target->set_inputs(fdm::Controls{});
      target->send(Command::reset());
    }
    if (wake - kStart > kRunaway) target->send(Command::shutdown());
    return wake;
  });
  Runtime rt(simulation(pitch_vehicle()), config(kEnd), &clock);
  target = &rt;
  rt.start();
  rt.join();

  ASSERT_TRUE(fault_seen);
  EXPECT_EQ(at_fault.run_state, RunState::Faulted);
  EXPECT_TRUE(at_fault.fault.active);
  EXPECT_EQ(at_fault.fault.step, 50u);
  EXPECT_EQ(at_fault.fault.time_s, 50 * kStep);
  EXPECT_EQ(at_fault.fault.inputs.throttle, 1.0);
  EXPECT_EQ(at_fault.step, 50u);  // the snapshot is of the last good state, and says so
  EXPECT_EQ(at_fault.time_s, 50 * kStep);
  fdm::Simulation good = simulation(pitch_vehicle());
  for (int i = 0; i < 50; ++i) good.step();
  EXPECT_EQ(at_fault.pos_ecef_m[0], good.state().pos_ecef_m.x());
  EXPECT_EQ(at_fault.vel_body_mps[2], good.state().vel_body_mps.z());

  // After the reset: a clean run of kEnd steps from the start.
  const Snapshot end = rt.snapshot();
  EXPECT_EQ(end.run_state, RunState::Stopped);
  EXPECT_FALSE(end.fault.active);
  fdm::Simulation offline = simulation(pitch_vehicle());
  for (std::uint64_t i = 0; i < kEnd; ++i) offline.step();
  EXPECT_TRUE(same_state(rt.simulation().state(), offline.state()));
}

TEST(RuntimeFakeClock, ARecorderThatFallsBehindLosesSamplesAndTheyAreCounted) {
  // A ring of 5 samples, one per step, nobody reading during the 20 steps: the first 5 are
  // kept, in order, and the other 15 are counted as overruns.
  FakeClock clock(kStart);
  fdm::rt::RuntimeConfig cfg = config(20);
  cfg.sample_capacity = 5;
  cfg.sample_every_steps = 1;
  Runtime rt(simulation(pitch_vehicle()), cfg, &clock);
  rt.start();
  rt.join();
  EXPECT_EQ(rt.snapshot().telemetry.sample_overruns, 15u);
  for (int i = 1; i <= 5; ++i) {
    const auto p = rt.next_sample();
    ASSERT_TRUE(p.has_value());
    EXPECT_EQ(p->time_s, i * kStep);
  }
  EXPECT_FALSE(rt.next_sample().has_value());
}

TEST(RuntimeFakeClock, StopReturnsAfterTheThreadEndedByItselfEvenWithAFullQueue) {
  // end_step reached: the thread has ended, nobody pops commands any more. stop() (and the
  // destructor) must still return, not spin forever trying to queue a Shutdown.
  FakeClock clock(kStart);
  fdm::rt::RuntimeConfig cfg = config(5);
  cfg.command_capacity = 2;
  Runtime rt(simulation(pitch_vehicle()), cfg, &clock);
  rt.start();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (rt.snapshot().run_state != RunState::Stopped && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_EQ(rt.snapshot().run_state, RunState::Stopped);
  while (rt.send(Command::pause())) {
  }
  auto stopped = std::async(std::launch::async, [&] { rt.stop(); });
  if (stopped.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
    std::fprintf(stderr, "FAILED: Runtime::stop() hangs after the thread ended by itself with a full queue\n");
    std::_Exit(1);  // a hung stop() cannot be recovered from: fail the program, not hang it
  }
  EXPECT_FALSE(rt.joinable());
  EXPECT_EQ(rt.simulation().step_count(), 5u);
}

}  // namespace

namespace {

TEST(RuntimeFakeClock, SeveralStepsPerFrameGiveTheSameStatesWithFewerWakeUps) {
  // A 10 ms step in a 50 ms frame: five steps per wake-up. The states must be those of the
  // offline run (framing changes when steps run, never what they compute), and the thread must
  // wake up once per frame: 100 steps in 20 cycles.
  constexpr std::uint64_t kEnd = 100;
  FakeClock clock(kStart);
  fdm::rt::RuntimeConfig cfg = config(kEnd);
  cfg.frame_s = 5 * kStep;
  cfg.max_sleep_s = cfg.frame_s;
  Runtime rt(simulation(pitch_vehicle()), cfg, &clock);
  rt.start();
  rt.join();
  fdm::Simulation offline = simulation(pitch_vehicle());
  for (std::uint64_t i = 0; i < kEnd; ++i) offline.step();
  EXPECT_TRUE(same_state(rt.simulation().state(), offline.state()));
  EXPECT_EQ(rt.snapshot().telemetry.cycles, kEnd / 5);
  EXPECT_EQ(rt.snapshot().step, kEnd);
}

TEST(RuntimeFakeClock, AFrameThatIsNotAWholeNumberOfStepsIsRejected) {
  FakeClock clock(kStart);
  fdm::rt::RuntimeConfig cfg = config(10);
  cfg.frame_s = 2.5 * kStep;
  EXPECT_THROW(Runtime(simulation(pitch_vehicle()), cfg, &clock), std::invalid_argument);
}

TEST(RuntimeFakeClock, ARuntimeCanBeStartedAgainAfterItStopped) {
  // end_step counts from the last reset: a second start finds the step count at the end already,
  // runs one more step and stops again; the thread must really run (step 11), not exit at once.
  FakeClock clock(kStart);
  Runtime rt(simulation(pitch_vehicle()), config(10), &clock);
  rt.start();
  rt.join();
  ASSERT_EQ(rt.snapshot().step, 10u);
  rt.start();
  rt.join();
  EXPECT_EQ(rt.snapshot().step, 11u);
  EXPECT_EQ(rt.snapshot().run_state, RunState::Stopped);
}

}  // namespace

namespace {

TEST(RuntimeFakeClock, GoingBelowTheTerrainIsAGroundImpactEvent) {
  // 5 m above flat ground (the ellipsoid), descending at 10 m/s, no gear: the body reaches the
  // ground after t = (-10 + sqrt(100 + 2 g 5)) / g = 0.408 s (g = 9.80 m/s^2 at 35 deg) at
  // 10 + g t = 14.0 m/s. The runtime checks at each publication, here every 10 ms step, so the
  // event is at most one step late; speeds agree to the 1 % that g and the late step allow.
  fdm::InitialConditions ic = start_ic();
  ic.position.height_m = 5.0;
  ic.vel_ned_mps = {0.0, 0.0, 10.0};
  ic.omega_body_rps.setZero();
  FakeClock clock(kStart);
  Runtime rt(simulation(flightsim::test::vehicle("falling", 2.0), ic), config(60), &clock);
  rt.start();
  rt.join();
  const Snapshot s = rt.snapshot();
  ASSERT_EQ(s.event_count, 1u);  // once, edge-triggered, although it stays below the ground
  const fdm::rt::Event& e = s.recent_events[0];
  EXPECT_EQ(e.kind, fdm::rt::EventKind::GroundImpact);
  const double g = 9.80, t = (-10.0 + std::sqrt(100.0 + 2.0 * g * 5.0)) / g;
  EXPECT_GE(e.time_s, t);
  EXPECT_LE(e.time_s, t + kStep + 1e-9);
  EXPECT_NEAR(e.value, 10.0 + g * t, 0.01 * (10.0 + g * t));
}

}  // namespace
