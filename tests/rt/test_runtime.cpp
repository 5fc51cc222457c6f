// The Runtime on a real thread against the real monotonic clock. Nothing here asserts a jitter
// or speed figure: wall-time bounds are either exact consequences of the design (the schedule
// never runs ahead of wall time) or deliberately loose lower bounds (half the expected rate),
// each justified where it is made. Waits for an effect poll the snapshot with a generous
// timeout that only matters when the effect never comes (a failure).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "fdm/rt/clock.h"
#include "fdm/rt/runtime.h"
#include "fdm/scenario.h"
#include "fdm/vehicle_reader.h"
#include "support/refdata.h"
#include "test_bodies.h"

namespace {

using namespace std::chrono_literals;
using fdm::rt::Command;
using fdm::rt::RunState;
using fdm::rt::Runtime;
using fdm::rt::Snapshot;

using flightsim::test::environment;
using flightsim::test::kDeg;
using flightsim::test::kStep;
using flightsim::test::simulation;
using flightsim::test::start_ic;
using flightsim::test::vehicle;
constexpr std::int64_t kPeriodNs = 10'000'000;  // kStep in ns
constexpr auto kTimeout = 10s;  // for an effect that should come within milliseconds

// The runtime's own clock (CLOCK_MONOTONIC), so wall-time bounds compare like with like.
std::int64_t wall_ns() {
  fdm::rt::MonotonicClock c;
  return c.now_ns();
}

// ---------------------------------------------------------------------------------------------
// Test vehicles

// Returns a NaN force once the throttle is past half: the injected numerical failure.
class NanAboveHalfThrottle final : public fdm::ForceModel {
 public:
  fdm::ForcesMoments compute(const fdm::FlightConditions& c) const override {
    fdm::ForcesMoments f;
    if (c.controls.throttle > 0.5) f.force_body_N.x() = std::numeric_limits<double>::quiet_NaN();
    return f;
  }
};

// The inputs of test step k: every field derived from k (exactly representable), so a mix of
// two sets is visible.
fdm::Controls numbered_inputs(int k) {
  fdm::Controls c;
  c.pitch = k / 64.0;
  c.roll = -k / 64.0;
  c.yaw = k / 128.0;
  c.flaps = k / 256.0;
  return c;
}
int number_of(const fdm::Controls& c) { return static_cast<int>(std::lround(c.pitch * 64.0)); }
bool is_numbered(const fdm::Controls& c) {
  const int k = number_of(c);
  return c.pitch == k / 64.0 && c.roll == -k / 64.0 && c.yaw == k / 128.0 && c.flaps == k / 256.0;
}

// Looks at the inputs every force evaluation sees (on the FDM thread, in order).
struct InputLog {
  std::atomic<std::uint64_t> calls{0};
  std::atomic<std::uint64_t> mixed{0};      // a set not produced by numbered_inputs
  std::atomic<std::uint64_t> backwards{0};  // an older set after a newer one
  std::atomic<int> latest{0};
};
class InputProbe final : public fdm::ForceModel {
 public:
  explicit InputProbe(InputLog* log) : log_(log) {}
  fdm::ForcesMoments compute(const fdm::FlightConditions& c) const override {
    log_->calls.fetch_add(1);
    if (!is_numbered(c.controls)) log_->mixed.fetch_add(1);
    const int k = number_of(c.controls);
    if (k < log_->latest.load()) log_->backwards.fetch_add(1);
    log_->latest.store(k);
    return {};
  }

 private:
  InputLog* log_;
};

std::shared_ptr<const fdm::Vehicle> nan_vehicle() {
  std::vector<std::unique_ptr<fdm::ForceModel>> m;
  m.push_back(std::make_unique<NanAboveHalfThrottle>());
  return vehicle("nan above half throttle", 2.0, std::move(m));
}


fdm::rt::RuntimeConfig config() {
  fdm::rt::RuntimeConfig c;
  c.realtime_priority = false;  // tests must not need (or take) real-time privileges
  c.max_sleep_s = 0.01;         // one sleep at most a step: commands are seen within 10 ms
  c.log = [](std::string_view) {};
  return c;
}

// Polls the snapshot until `pred` holds; nullopt after kTimeout.
template <class Pred>
std::optional<Snapshot> wait_for(const Runtime& rt, Pred pred) {
  const auto deadline = std::chrono::steady_clock::now() + kTimeout;
  for (;;) {
    const Snapshot s = rt.snapshot();
    if (pred(s)) return s;
    if (std::chrono::steady_clock::now() > deadline) return std::nullopt;
    std::this_thread::sleep_for(1ms);
  }
}
std::optional<Snapshot> wait_for_step(const Runtime& rt, std::uint64_t step) {
  return wait_for(rt, [&](const Snapshot& s) { return s.step >= step; });
}

bool finite(const Snapshot& s) {
  for (double v : s.pos_ecef_m) if (!std::isfinite(v)) return false;
  for (double v : s.att_ecef_wxyz) if (!std::isfinite(v)) return false;
  for (double v : s.vel_body_mps) if (!std::isfinite(v)) return false;
  for (double v : s.omega_body_rps) if (!std::isfinite(v)) return false;
  return true;
}

std::array<double, 3> position_of(const fdm::RigidBodyState& st) {
  return {st.pos_ecef_m.x(), st.pos_ecef_m.y(), st.pos_ecef_m.z()};
}

// ---------------------------------------------------------------------------------------------

TEST(Runtime, PublishesTheInitialStateBeforeStartingAndSaysWhichSchedulingItGot) {
  std::mutex m;
  std::vector<std::string> lines;
  fdm::rt::RuntimeConfig cfg = config();
  cfg.log = [&](std::string_view l) {
    std::lock_guard<std::mutex> lock(m);
    lines.emplace_back(l);
  };
  Runtime rt(simulation(vehicle("plain", 2.0)), cfg);
  const Snapshot before = rt.snapshot();
  EXPECT_EQ(before.run_state, RunState::Starting);
  EXPECT_EQ(before.step, 0u);
  EXPECT_EQ(before.pos_ecef_m, position_of(fdm::initial_state(start_ic(), environment())));
  rt.start();
  ASSERT_TRUE(wait_for(rt, [](const Snapshot& s) { return s.run_state == RunState::Running; }));
  rt.stop();
  EXPECT_EQ(rt.snapshot().run_state, RunState::Stopped);
  std::lock_guard<std::mutex> lock(m);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("SCHED_OTHER"), std::string::npos) << lines[0];
}

TEST(Runtime, ReachesTheRequestedRate) {
  Runtime rt(simulation(vehicle("plain", 2.0)), config());
  const std::int64_t w0 = wall_ns();
  rt.start();
  std::this_thread::sleep_for(500ms);
  const Snapshot s = rt.snapshot();
  const std::int64_t w1 = wall_ns();
  rt.stop();

  // Upper bound, exact: the schedule starts after w0 with one step due at once and one per
  // 10 ms after it, and no step ever runs before its deadline, so by w1 at most
  // floor((w1 - w0) / 10 ms) + 1 steps were due; steps run plus steps dropped cannot exceed it.
  const std::int64_t due_max = (w1 - w0) / kPeriodNs + 1;
  EXPECT_LE(static_cast<std::int64_t>(s.step + s.telemetry.dropped_steps), due_max);
  // Lower bound, loose on purpose: half the steps the elapsed time asks for. The loop loses
  // steps only to stalls longer than the 50 ms catch-up bound, so this fails only if the
  // machine stole more than ~250 ms of the 0.5 s from the thread, or the loop ran slow.
  const double expected = static_cast<double>(w1 - w0) / kPeriodNs;
  EXPECT_GE(static_cast<double>(s.step), 0.5 * expected) << "expected about " << expected;
  EXPECT_EQ(s.time_s, static_cast<double>(s.step) * kStep);

  // Telemetry: every step is the first of a cycle or a catch-up step after it.
  const fdm::rt::Telemetry& t = s.telemetry;
  EXPECT_GT(t.cycles, 0u);
  EXPECT_EQ(t.cycles + t.catch_up_steps, s.step);
  EXPECT_LE(t.step_compute_p50_ns, t.step_compute_p99_ns);
  EXPECT_LE(t.step_compute_p99_ns, t.step_compute_max_ns);
  EXPECT_GT(t.step_compute_max_ns, 0);  // a step takes time on a real clock
  EXPECT_LE(t.lateness_p50_ns, t.lateness_p99_ns);
  EXPECT_LE(t.lateness_p99_ns, t.lateness_max_ns);
  EXPECT_GE(t.lateness_p50_ns, 0);
  EXPECT_EQ(t.rejected_commands, 0u);
}

TEST(Runtime, PauseResumeResetAndRepositionTakeEffect) {
  const auto v = vehicle("plain", 2.0);
  Runtime rt(simulation(v), config());
  const fdm::Environment env;
  rt.start();
  ASSERT_TRUE(wait_for_step(rt, 5));

  // Pause: the step number stops advancing. 100 ms is ten steps that must not happen.
  ASSERT_TRUE(rt.send(Command::pause()));
  const auto paused = wait_for(rt, [](const Snapshot& s) { return s.run_state == RunState::Paused; });
  ASSERT_TRUE(paused);
  std::this_thread::sleep_for(100ms);
  Snapshot s = rt.snapshot();
  EXPECT_EQ(s.run_state, RunState::Paused);
  EXPECT_EQ(s.step, paused->step);
  EXPECT_EQ(s.pos_ecef_m, paused->pos_ecef_m);

  // Reset (while paused, so the result can be seen exactly): step 0 at the initial position.
  ASSERT_TRUE(rt.send(Command::reset()));
  const auto reset = wait_for(rt, [](const Snapshot& x) { return x.step == 0; });
  ASSERT_TRUE(reset);
  EXPECT_EQ(reset->time_s, 0.0);
  EXPECT_EQ(reset->pos_ecef_m, position_of(fdm::initial_state(start_ic(), env)));
  EXPECT_EQ(reset->run_state, RunState::Paused);  // a reset does not resume

  // Reposition: the state is the new initial state, exactly.
  fdm::InitialConditions there = start_ic();
  there.position = {-33.9 * kDeg, 18.6 * kDeg, 1500.0};
  there.vel_ned_mps = {0.0, 80.0, 0.0};
  const fdm::RigidBodyState there_state = fdm::initial_state(there, env);
  ASSERT_TRUE(rt.send(Command::reposition(there)));
  const auto moved = wait_for(rt, [&](const Snapshot& x) { return x.pos_ecef_m == position_of(there_state); });
  ASSERT_TRUE(moved) << "the reposition never showed";
  EXPECT_EQ(moved->vel_body_mps[1], there_state.vel_body_mps.y());

  // Resume: steps again, from the new place (within 100 m/s x the time run of it).
  ASSERT_TRUE(rt.send(Command::resume()));
  const auto resumed = wait_for(rt, [](const Snapshot& x) { return x.run_state == RunState::Running && x.step >= 3; });
  ASSERT_TRUE(resumed);
  const Eigen::Vector3d p(resumed->pos_ecef_m[0], resumed->pos_ecef_m[1], resumed->pos_ecef_m[2]);
  EXPECT_LT((p - there_state.pos_ecef_m).norm(), 100.0 * resumed->time_s + 1.0);

  // Reset while running: the step count goes back (to a few steps at most by the time we look).
  ASSERT_TRUE(wait_for_step(rt, 30));
  ASSERT_TRUE(rt.send(Command::reset()));
  const auto again = wait_for(rt, [](const Snapshot& x) { return x.step < 30; });
  ASSERT_TRUE(again);
  EXPECT_EQ(again->time_s, static_cast<double>(again->step) * kStep);
  EXPECT_EQ(again->run_state, RunState::Running);
  rt.stop();
}

TEST(Runtime, InputsAreAppliedInOrderOneConsistentSetPerStep) {
  InputLog log;
  std::vector<std::unique_ptr<fdm::ForceModel>> m;
  m.push_back(std::make_unique<InputProbe>(&log));
  Runtime rt(simulation(vehicle("probe", 2.0, std::move(m))), config());
  rt.set_inputs(numbered_inputs(0));
  rt.start();

  // A reader checks every snapshot's inputs while they change.
  std::atomic<bool> done{false};
  std::atomic<int> reader_mixed{0}, reader_backwards{0};
  std::thread reader([&] {
    int last = 0;
    while (!done.load()) {
      const fdm::Controls c = rt.snapshot().controls;
      if (!is_numbered(c)) reader_mixed.fetch_add(1);
      if (number_of(c) < last) reader_backwards.fetch_add(1);
      last = number_of(c);
    }
  });
  for (int k = 1; k <= 30; ++k) {
    rt.set_inputs(numbered_inputs(k));
    // The latest inputs are used by a step soon: the snapshot shows the set that step used.
    ASSERT_TRUE(wait_for(rt, [&](const Snapshot& s) { return number_of(s.controls) == k; })) << "set " << k;
  }
  done.store(true);
  reader.join();
  rt.stop();
  EXPECT_EQ(number_of(rt.simulation().controls()), 30);
  EXPECT_GT(log.calls.load(), 4u * 30u);  // four evaluations per RK4 step, at least 30 steps
  EXPECT_EQ(log.mixed.load(), 0u);
  EXPECT_EQ(log.backwards.load(), 0u);
  EXPECT_EQ(log.latest.load(), 30);
  EXPECT_EQ(reader_mixed.load(), 0);
  EXPECT_EQ(reader_backwards.load(), 0);
}

TEST(Runtime, StopReturnsWithin100Milliseconds) {
  // The loop sleeps at most max_sleep_s = 10 ms and looks at the commands on every wake-up, so
  // a Shutdown is seen within one sleep; 100 ms (the bound) leaves 90 ms for the
  // scheduler to run the thread and join it. Checked while running and while paused (when
  // the loop only sleeps).
  for (const bool pause : {false, true}) {
    Runtime rt(simulation(vehicle("plain", 2.0)), config());
    rt.start();
    ASSERT_TRUE(wait_for_step(rt, 3));
    if (pause) {
      ASSERT_TRUE(rt.send(Command::pause()));
      ASSERT_TRUE(wait_for(rt, [](const Snapshot& s) { return s.run_state == RunState::Paused; }));
    }
    const auto t0 = std::chrono::steady_clock::now();
    rt.stop();
    const auto dt = std::chrono::steady_clock::now() - t0;
    EXPECT_LT(dt, 100ms) << (pause ? "paused" : "running") << ": "
                         << std::chrono::duration<double, std::milli>(dt).count() << " ms";
    EXPECT_FALSE(rt.joinable());
    EXPECT_EQ(rt.snapshot().run_state, RunState::Stopped);
  }
}

TEST(Runtime, ReadersNeverSeeATornOrOutOfOrderSnapshot) {
  Runtime rt(simulation(vehicle("plain", 2.0)), config());
  constexpr int kReaders = 3;
  constexpr std::uint64_t kSteps = 40;  // 0.4 s of running under the readers
  std::atomic<bool> done{false};
  std::atomic<std::uint64_t> bad{0}, distinct{0};
  std::vector<std::thread> readers;
  for (int r = 0; r < kReaders; ++r)
    readers.emplace_back([&] {
      std::uint64_t last_seq = 0, last_step = 0, last_cycles = 0, seen = 0, reads = 0;
      while (!done.load(std::memory_order_relaxed)) {
        const Snapshot s = rt.snapshot();
        // In order: nothing published goes backwards (no reset in this test).
        if (s.sequence < last_seq || s.step < last_step || s.telemetry.cycles < last_cycles) bad.fetch_add(1);
        // Whole: the fields of one publication agree with each other exactly.
        if (s.time_s != static_cast<double>(s.step) * kStep) bad.fetch_add(1);
        if (s.sample.time_s != s.time_s) bad.fetch_add(1);
        if (s.sample.x_ecef_m != s.pos_ecef_m[0] || s.sample.y_ecef_m != s.pos_ecef_m[1] ||
            s.sample.z_ecef_m != s.pos_ecef_m[2])
          bad.fetch_add(1);
        if (s.sample.p_dps != s.omega_body_rps[0] * (180.0 / 3.14159265358979323846)) bad.fetch_add(1);
        if (s.sequence != last_seq) ++seen;
        last_seq = s.sequence;
        last_step = s.step;
        last_cycles = s.telemetry.cycles;
        if (++reads % 32 == 0) std::this_thread::yield();  // hammer, but let the FDM thread run
      }
      distinct.fetch_add(seen);
    });
  rt.start();
  const bool reached = wait_for_step(rt, kSteps).has_value();
  done.store(true);
  for (auto& t : readers) t.join();
  rt.stop();
  ASSERT_TRUE(reached);
  EXPECT_EQ(bad.load(), 0u);
  // Each reader must have seen the snapshot change many times for the test to mean anything:
  // 40 steps are 40+ publications; a reader polling continuously sees most of them.
  EXPECT_GE(distinct.load(), static_cast<std::uint64_t>(kReaders) * 10);
}

TEST(Runtime, ANaNIsAFaultThatKeepsTheLastGoodStateAndResetClearsIt) {
  const auto v = nan_vehicle();
  Runtime rt(simulation(v), config());
  rt.start();
  ASSERT_TRUE(wait_for_step(rt, 5));
  fdm::Controls bad;
  bad.throttle = 1.0;
  rt.set_inputs(bad);
  const auto f = wait_for(rt, [](const Snapshot& s) { return s.run_state == RunState::Faulted; });
  ASSERT_TRUE(f) << "no fault";
  EXPECT_TRUE(f->fault.active);
  // The NaN force acts on the velocity; by the end of the RK4 step it has spread to the body
  // rate, attitude and position too, but the fault must name the variable it acted on.
  const std::string var(f->fault.variable.data());
  EXPECT_EQ(var.rfind("vel_body_mps.", 0), 0u) << "fault variable '" << var << "'";
  EXPECT_TRUE(std::isnan(f->fault.value));
  EXPECT_EQ(f->fault.inputs.throttle, 1.0);
  EXPECT_GE(f->fault.step, 5u);
  EXPECT_EQ(f->fault.time_s, static_cast<double>(f->fault.step) * kStep);

  // The snapshot holds the last good state, and says which step it is.
  EXPECT_TRUE(finite(*f));
  EXPECT_EQ(f->step, f->fault.step);
  EXPECT_EQ(f->time_s, f->fault.time_s);
  EXPECT_EQ(f->sample.time_s, f->time_s);
  fdm::Simulation offline = simulation(v);  // every step before the fault ran with no inputs
  for (std::uint64_t i = 0; i < f->fault.step; ++i) offline.step();
  EXPECT_EQ(f->pos_ecef_m, position_of(offline.state()));
  EXPECT_EQ(f->vel_body_mps[0], offline.state().vel_body_mps.x());
  EXPECT_EQ(f->omega_body_rps[2], offline.state().omega_body_rps.z());
  EXPECT_EQ(f->att_ecef_wxyz[0], offline.state().att_ecef.w());

  // Faulted, it stays there: no step for 50 ms (five periods).
  std::this_thread::sleep_for(50ms);
  const Snapshot still = rt.snapshot();
  EXPECT_EQ(still.run_state, RunState::Faulted);
  EXPECT_EQ(still.step, f->step);
  EXPECT_EQ(still.pos_ecef_m, f->pos_ecef_m);

  // Good inputs and a reset: the fault is cleared and it runs again.
  rt.set_inputs(fdm::Controls{});
  ASSERT_TRUE(rt.send(Command::reset()));
  const auto running = wait_for(rt, [](const Snapshot& s) { return s.run_state == RunState::Running && s.step >= 3; });
  ASSERT_TRUE(running);
  EXPECT_FALSE(running->fault.active);
  EXPECT_TRUE(finite(*running));
  rt.stop();
}

TEST(Runtime, TimeAccelerationFourRunsAboutFourTimesWallTime) {
  Runtime rt(simulation(vehicle("plain", 2.0)), config());
  rt.start();
  ASSERT_TRUE(wait_for_step(rt, 2));
  ASSERT_TRUE(rt.send(Command::time_acceleration(4.0)));
  ASSERT_TRUE(wait_for(rt, [](const Snapshot& s) { return s.time_acceleration == 4.0; }));
  ASSERT_TRUE(rt.send(Command::time_acceleration(32.0)));  // out of range: refused and counted
  ASSERT_TRUE(wait_for(rt, [](const Snapshot& s) { return s.telemetry.rejected_commands == 1; }));

  const std::int64_t w0a = wall_ns();
  const Snapshot s0 = rt.snapshot();
  const std::int64_t w0b = wall_ns();
  std::this_thread::sleep_for(400ms);
  const std::int64_t w1a = wall_ns();
  const Snapshot s1 = rt.snapshot();
  const std::int64_t w1b = wall_ns();
  rt.stop();
  EXPECT_EQ(s1.time_acceleration, 4.0);
  const double sim = s1.time_s - s0.time_s;
  // Upper bound, from the design: no step runs before its deadline (one per 2.5 ms). Steps due
  // before the first reading but not yet run then are at most two catch-up bursts of 5 steps
  // (one in progress, one on the next wake-up), 0.1 s of simulated time, plus one step.
  const double outer = static_cast<double>(w1b - w0a) * 1e-9;
  EXPECT_LE(sim, 4.0 * outer + 0.11 + 1e-9);
  // Lower bound, loose: half of 4x. Still twice what an ignored command (1x) would give.
  const double inner = static_cast<double>(w1a - w0b) * 1e-9;
  EXPECT_GE(sim, 0.5 * 4.0 * inner) << "simulated " << sim << " s in " << inner << " s";
}

TEST(Runtime, FreezesHoldPositionOrAttitudeWhileTimeGoesOn) {
  Runtime rt(simulation(vehicle("plain", 2.0)), config());
  rt.start();
  const auto a = wait_for_step(rt, 3);
  ASSERT_TRUE(a);
  const auto b = wait_for_step(rt, a->step + 5);
  ASSERT_TRUE(b);
  ASSERT_NE(a->pos_ecef_m, b->pos_ecef_m);  // it does move without the freeze

  fdm::rt::Freezes pos;
  pos.position = true;
  ASSERT_TRUE(rt.send(Command::set_freezes(pos)));
  const auto f0 = wait_for(rt, [](const Snapshot& s) { return s.freezes.position; });
  ASSERT_TRUE(f0);
  const auto f1 = wait_for_step(rt, f0->step + 10);
  ASSERT_TRUE(f1);
  EXPECT_EQ(f1->pos_ecef_m, f0->pos_ecef_m);           // held exactly
  EXPECT_GT(f1->time_s, f0->time_s);                   // while time goes on
  EXPECT_NE(f1->att_ecef_wxyz, f0->att_ecef_wxyz);     // and the rest moves
  EXPECT_NE(f1->vel_body_mps, f0->vel_body_mps);

  fdm::rt::Freezes att;
  att.attitude = true;
  ASSERT_TRUE(rt.send(Command::set_freezes(att)));
  const auto g0 = wait_for(rt, [](const Snapshot& s) { return s.freezes.attitude && !s.freezes.position; });
  ASSERT_TRUE(g0);
  const auto g1 = wait_for_step(rt, g0->step + 10);
  ASSERT_TRUE(g1);
  EXPECT_EQ(g1->att_ecef_wxyz, g0->att_ecef_wxyz);
  EXPECT_EQ(g1->omega_body_rps, g0->omega_body_rps);
  EXPECT_NE(g1->pos_ecef_m, g0->pos_ecef_m);

  ASSERT_TRUE(rt.send(Command::set_freezes(fdm::rt::Freezes{})));
  const auto h0 = wait_for(rt, [](const Snapshot& s) { return !s.freezes.attitude && !s.freezes.position; });
  ASSERT_TRUE(h0);
  const auto h1 = wait_for_step(rt, h0->step + 5);
  ASSERT_TRUE(h1);
  EXPECT_NE(h1->att_ecef_wxyz, h0->att_ecef_wxyz);
  EXPECT_NE(h1->pos_ecef_m, h0->pos_ecef_m);
  rt.stop();
}

// Fuel freeze: the C172 burns fuel in cruise; frozen, its tanks keep their contents exactly while
// time goes on; thawed, it burns again.
TEST(Runtime, FuelFreezeHoldsTheTanks) {
  const fdm::Scenario sc = fdm::load_scenario(std::string(FLIGHTSIM_DATA_DIR) + "/scenarios/c172/cruise.xml");
  Runtime rt(fdm::Simulation(fdm::load_scenario_vehicle(sc), sc.environment(), sc.initial, sc.step_s), config());
  rt.set_inputs(sc.controls);
  rt.start();
  const auto a = wait_for_step(rt, 3);
  ASSERT_TRUE(a);
  const auto b = wait_for_step(rt, a->step + 20);
  ASSERT_TRUE(b);
  ASSERT_LT(b->instruments.fuel_kg, a->instruments.fuel_kg);  // it burns

  fdm::rt::Freezes fuel;
  fuel.fuel = true;
  ASSERT_TRUE(rt.send(Command::set_freezes(fuel)));
  const auto f0 = wait_for(rt, [](const Snapshot& s) { return s.freezes.fuel; });
  ASSERT_TRUE(f0);
  const auto f1 = wait_for_step(rt, f0->step + 20);
  ASSERT_TRUE(f1);
  EXPECT_EQ(f1->instruments.fuel_kg, f0->instruments.fuel_kg);
  EXPECT_GT(f1->time_s, f0->time_s);

  ASSERT_TRUE(rt.send(Command::set_freezes(fdm::rt::Freezes{})));
  const auto h0 = wait_for(rt, [](const Snapshot& s) { return !s.freezes.fuel; });
  ASSERT_TRUE(h0);
  const auto h1 = wait_for_step(rt, h0->step + 20);
  ASSERT_TRUE(h1);
  EXPECT_LT(h1->instruments.fuel_kg, h0->instruments.fuel_kg);
  rt.stop();
}

// The snapshot shows the surfaces where the flight controls have put them: the C172's flap motor
// takes 9 s for the travel, so a moment after the lever goes to full the flaps are part way, and
// moving, while the snapshot's inputs say full.
TEST(Runtime, TheSnapshotShowsTheFlapsWhereTheirMotorHasPutThem) {
  const fdm::Scenario sc = fdm::load_scenario(std::string(FLIGHTSIM_DATA_DIR) + "/scenarios/c172/cruise.xml");
  Runtime rt(fdm::Simulation(fdm::load_scenario_vehicle(sc), sc.environment(), sc.initial, sc.step_s), config());
  fdm::Controls c = sc.controls;
  rt.set_inputs(c);
  rt.start();
  ASSERT_TRUE(wait_for_step(rt, 3));
  c.flaps = 1.0;
  rt.set_inputs(c);
  const auto a = wait_for(rt, [](const Snapshot& s) { return s.surfaces.flaps > 0.0; });
  ASSERT_TRUE(a);
  const auto b = wait_for_step(rt, a->step + 20);
  ASSERT_TRUE(b);
  rt.stop();
  EXPECT_EQ(b->controls.flaps, 1.0);
  EXPECT_GT(b->surfaces.flaps, a->surfaces.flaps);
  // The motor's constant speed: 1/9 of the travel per second of the steps between the two.
  const double steps = static_cast<double>(b->step - a->step);
  EXPECT_NEAR(b->surfaces.flaps - a->surfaces.flaps, steps * sc.step_s / 9.0, 1e-12);
}

TEST(Runtime, ChangeOfAircraftSwitchesTheVehicleInTheCurrentState) {
  Runtime rt(simulation(vehicle("first", 2.0)), config());
  rt.start();
  ASSERT_TRUE(wait_for_step(rt, 5));
  ASSERT_TRUE(rt.send(Command::change_vehicle(nullptr)));  // refused and counted
  ASSERT_TRUE(wait_for(rt, [](const Snapshot& s) { return s.telemetry.rejected_commands == 1; }));
  ASSERT_TRUE(rt.send(Command::change_vehicle(vehicle("second", 3.0))));
  // ChangeVehicle publishes when applied; wait for a few more steps on the new vehicle.
  const std::uint64_t seq = rt.snapshot().sequence;
  ASSERT_TRUE(wait_for(rt, [&](const Snapshot& s) { return s.sequence > seq + 5; }));
  const Snapshot s = rt.snapshot();
  rt.stop();
  EXPECT_EQ(rt.simulation().vehicle().name(), "second");
  EXPECT_EQ(rt.simulation().vehicle().mass().mass_kg, 3.0);
  EXPECT_GT(s.step, 5u);  // the state went on: no reset with the change
  EXPECT_EQ(s.telemetry.rejected_commands, 1u);
}

// The same scenario on the thread and offline: the same numbers, bit for bit.
TEST(Runtime, DeterministicAgainstTheOfflineRun) {
  fdm::Scenario sc = fdm::load_scenario(flightsim::test::data_dir() / "scenarios/nasa/atmos_03.xml");
  ASSERT_EQ(sc.step_s, 0.01);
  ASSERT_EQ(sc.steps_per_output(), 10u);
  const auto v = fdm::load_vehicle(sc.vehicle_file);
  constexpr std::uint64_t kEnd = 300;

  sc.duration_s = static_cast<double>(kEnd) * sc.step_s;  // the offline run: the same 300 steps
  ASSERT_EQ(sc.step_count(), kEnd);
  std::vector<fdm::TrajectoryPoint> offline;
  const fdm::Simulation final_offline = fdm::run_scenario(sc, v, [&](const fdm::TrajectoryPoint& p) { offline.push_back(p); });
  ASSERT_EQ(offline.size(), kEnd / 10 + 1);  // t = 0 and every 10 steps

  fdm::rt::RuntimeConfig cfg = config();
  cfg.end_step = kEnd;
  cfg.sample_capacity = 64;  // room for all 30: none may be lost even if this thread is slow
  cfg.sample_every_steps = 10;
  Runtime rt(fdm::Simulation(v, sc.environment(), sc.initial, sc.step_s), cfg);
  // x16 so the 3 s of simulated time take 0.19 s: pacing does not change what is computed.
  ASSERT_TRUE(rt.send(Command::time_acceleration(16.0)));
  rt.start();
  std::vector<fdm::TrajectoryPoint> online;
  const auto deadline = std::chrono::steady_clock::now() + kTimeout;
  while (rt.snapshot().run_state != RunState::Stopped) {  // read while it runs, as a recorder would
    while (auto p = rt.next_sample()) online.push_back(*p);
    if (std::chrono::steady_clock::now() > deadline) {
      rt.stop();
      FAIL() << "the run did not end by itself at end_step";
    }
    std::this_thread::sleep_for(2ms);
  }
  rt.join();
  while (auto p = rt.next_sample()) online.push_back(*p);
  const Snapshot last = rt.snapshot();
  EXPECT_EQ(last.step, kEnd);
  EXPECT_EQ(last.telemetry.sample_overruns, 0u);

  ASSERT_EQ(online.size(), kEnd / 10);  // the stream starts after the first step
  for (std::size_t i = 0; i < online.size(); ++i) {
    EXPECT_EQ(online[i].time_s, offline[i + 1].time_s);
    EXPECT_EQ(std::memcmp(&online[i], &offline[i + 1], sizeof(fdm::TrajectoryPoint)), 0) << "sample " << i;
  }
  const fdm::RigidBodyState& a = rt.simulation().state();
  const fdm::RigidBodyState& b = final_offline.state();
  EXPECT_EQ(std::memcmp(a.pos_ecef_m.data(), b.pos_ecef_m.data(), 3 * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a.vel_body_mps.data(), b.vel_body_mps.data(), 3 * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a.omega_body_rps.data(), b.omega_body_rps.data(), 3 * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a.att_ecef.coeffs().data(), b.att_ecef.coeffs().data(), 4 * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&last.sample, &offline.back(), sizeof(fdm::TrajectoryPoint)), 0);
}

}  // namespace
