// The pacing logic against a fake clock: deterministic, no threads, no real time. Every figure
// here is exact integer nanosecond arithmetic, so the assertions are equalities.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "fake_clock.h"
#include "fdm/rt/pacer.h"

namespace {

using flightsim::test::FakeClock;
using flightsim::test::kMs;

constexpr double kStep = 0.01;  // 10 ms
constexpr int kBound = 5;       // 50 ms of catch-up at 10 ms (RuntimeConfig::max_lag_s = 0.05)

TEST(Pacer, RunsOneStepPerPeriodAndNeverAheadOfWallTime) {
  FakeClock clock(123 * kMs);  // an arbitrary origin: nothing may depend on time zero
  fdm::rt::Pacer pacer(kStep, kBound);
  const std::int64_t t0 = clock.now_ns();
  pacer.start(t0);
  EXPECT_EQ(pacer.period_ns(), 10 * kMs);

  // Poll every 0.1 ms for one second. A step k (k = 0, 1, ...) is due at t0 + k * 10 ms, so at
  // every instant the steps run so far must be exactly floor(elapsed / 10 ms) + 1: one more
  // would be a step ahead of wall time, one fewer a late one.
  std::int64_t total = 0;
  for (std::int64_t t = t0; t <= t0 + 1000 * kMs; t += kMs / 10) {
    clock.set(t);
    const fdm::rt::Pacer::Plan p = pacer.plan(clock.now_ns());
    EXPECT_LE(p.steps, 1) << "back-to-back steps without a stall at t = " << t - t0;
    EXPECT_EQ(p.dropped, 0);
    if (p.steps > 0) {
      EXPECT_EQ(p.lateness_ns, 0);  // the polls fall exactly on the deadlines
    }
    total += p.steps;
    ASSERT_EQ(total, (t - t0) / (10 * kMs) + 1) << "at t = " << t - t0 << " ns";
    ASSERT_GT(pacer.next_deadline_ns(), t);  // the next step is always in the future
  }
  EXPECT_EQ(total, 101);
}

TEST(Pacer, NoStepEvenOneNanosecondEarly) {
  fdm::rt::Pacer pacer(kStep, kBound);
  pacer.start(0);
  ASSERT_EQ(pacer.plan(0).steps, 1);  // the first step is due at once
  EXPECT_EQ(pacer.plan(10 * kMs - 1).steps, 0);
  const fdm::rt::Pacer::Plan p = pacer.plan(10 * kMs);
  EXPECT_EQ(p.steps, 1);
  EXPECT_EQ(p.lateness_ns, 0);
}

TEST(Pacer, CatchesUpAfterAStallWithinTheBound) {
  fdm::rt::Pacer pacer(kStep, kBound);
  pacer.start(0);
  ASSERT_EQ(pacer.plan(0).steps, 1);
  // The loop should have woken at 10 ms and woke 35 ms late, at 45 ms: the steps due at 10, 20,
  // 30 and 40 ms run back to back, exactly 4, none dropped (4 <= the bound of 5).
  const fdm::rt::Pacer::Plan p = pacer.plan(45 * kMs);
  EXPECT_EQ(p.steps, 4);
  EXPECT_EQ(p.dropped, 0);
  EXPECT_EQ(p.lateness_ns, 35 * kMs);
  // The schedule is unchanged by the stall: the next step is the one due at 50 ms.
  EXPECT_EQ(pacer.next_deadline_ns(), 50 * kMs);
  EXPECT_EQ(pacer.plan(50 * kMs - 1).steps, 0);
  EXPECT_EQ(pacer.plan(50 * kMs).steps, 1);
}

TEST(Pacer, DropsWhatIsBeyondTheBoundAndThenKeepsTheNormalRate) {
  fdm::rt::Pacer pacer(kStep, kBound);
  pacer.start(0);
  ASSERT_EQ(pacer.plan(0).steps, 1);
  // A 200 ms stall past the deadline at 10 ms: the steps due at 10, 20, ..., 210 ms (21 of them)
  // are due at once; 5 (50 ms, the bound) run, the other 16 are dropped.
  const fdm::rt::Pacer::Plan p = pacer.plan(210 * kMs);
  EXPECT_EQ(p.steps, 5);
  EXPECT_EQ(p.dropped, 16);
  EXPECT_EQ(p.lateness_ns, 200 * kMs);
  // Afterwards one step per 10 ms again, on the original grid, without a second burst.
  EXPECT_EQ(pacer.next_deadline_ns(), 220 * kMs);
  std::int64_t total = 0;
  for (std::int64_t t = 210 * kMs + kMs; t <= 520 * kMs; t += kMs) {
    const fdm::rt::Pacer::Plan q = pacer.plan(t);
    EXPECT_LE(q.steps, 1);
    EXPECT_EQ(q.dropped, 0);
    total += q.steps;
  }
  EXPECT_EQ(total, 31);  // the steps due at 220, 230, ..., 520 ms
}

TEST(Pacer, AStallOfExactlyTheBoundDropsNothing) {
  fdm::rt::Pacer pacer(kStep, kBound);
  pacer.start(0);
  ASSERT_EQ(pacer.plan(0).steps, 1);
  const fdm::rt::Pacer::Plan at_bound = pacer.plan(10 * kMs + 40 * kMs);  // 5 due: all run
  EXPECT_EQ(at_bound.steps, 5);
  EXPECT_EQ(at_bound.dropped, 0);
  const fdm::rt::Pacer::Plan beyond = pacer.plan(60 * kMs + 50 * kMs);  // 6 due: one dropped
  EXPECT_EQ(beyond.steps, 5);
  EXPECT_EQ(beyond.dropped, 1);
}

// Steps run in [from, to] when polling every `poll` ns.
std::int64_t steps_between(fdm::rt::Pacer& pacer, std::int64_t from, std::int64_t to, std::int64_t poll) {
  std::int64_t total = 0;
  for (std::int64_t t = from; t <= to; t += poll) {
    const fdm::rt::Pacer::Plan p = pacer.plan(t);
    EXPECT_EQ(p.dropped, 0);
    total += p.steps;
  }
  return total;
}

TEST(Pacer, TimeAccelerationFourRunsFourStepsPerTenMilliseconds) {
  fdm::rt::Pacer pacer(kStep, kBound);
  pacer.start(0);
  ASSERT_EQ(pacer.plan(0).steps, 1);
  pacer.set_time_acceleration(4.0, 0);
  EXPECT_EQ(pacer.time_acceleration(), 4.0);
  EXPECT_EQ(pacer.period_ns(), 2'500'000);  // 10 ms of simulated time per 2.5 ms of wall time
  // Polled every 0.5 ms: each 10 ms window of wall time holds exactly 4 steps.
  for (int w = 0; w < 20; ++w) {
    const std::int64_t from = w * 10 * kMs + kMs / 2;
    EXPECT_EQ(steps_between(pacer, from, from + 10 * kMs - kMs / 2, kMs / 2), 4) << "window " << w;
  }
}

TEST(Pacer, TimeAccelerationAQuarterRunsOneStepPerFortyMilliseconds) {
  fdm::rt::Pacer pacer(kStep, kBound);
  pacer.start(0);
  ASSERT_EQ(pacer.plan(0).steps, 1);
  pacer.set_time_acceleration(0.25, 0);
  EXPECT_EQ(pacer.period_ns(), 40 * kMs);
  EXPECT_EQ(steps_between(pacer, kMs, 40 * kMs - 1, kMs), 0);  // nothing before 40 ms
  EXPECT_EQ(steps_between(pacer, 40 * kMs, 400 * kMs, kMs), 10);  // 40, 80, ..., 400 ms
}

TEST(Pacer, TimeAccelerationOutOfRangeThrowsAndChangesNothing) {
  fdm::rt::Pacer pacer(kStep, kBound);
  pacer.start(0);
  for (double bad : {0.0, 0.2499, 16.001, 100.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(pacer.set_time_acceleration(bad, 0), std::invalid_argument) << bad;
    EXPECT_EQ(pacer.time_acceleration(), 1.0);
    EXPECT_EQ(pacer.period_ns(), 10 * kMs);
    EXPECT_EQ(pacer.next_deadline_ns(), 0);
  }
  EXPECT_NO_THROW(pacer.set_time_acceleration(0.25, 0));  // the limits themselves are valid
  EXPECT_NO_THROW(pacer.set_time_acceleration(16.0, 0));
  EXPECT_EQ(pacer.period_ns(), 625'000);
}

TEST(Pacer, InvalidConstructionThrows) {
  EXPECT_THROW(fdm::rt::Pacer(0.0, 5), std::invalid_argument);
  EXPECT_THROW(fdm::rt::Pacer(-0.01, 5), std::invalid_argument);
  EXPECT_THROW(fdm::rt::Pacer(std::numeric_limits<double>::quiet_NaN(), 5), std::invalid_argument);
  EXPECT_THROW(fdm::rt::Pacer(0.01, 0), std::invalid_argument);
}

TEST(Pacer, RestartAfterAPauseDoesNotCatchUpThePausedTime) {
  fdm::rt::Pacer pacer(kStep, kBound);
  pacer.start(0);
  EXPECT_EQ(steps_between(pacer, 0, 100 * kMs, kMs), 11);
  // Paused for a second: plan() is not called. Restarting at the resume time runs one step at
  // once, with no lateness and nothing dropped, as if the pause had never been.
  pacer.start(1100 * kMs);
  const fdm::rt::Pacer::Plan p = pacer.plan(1100 * kMs);
  EXPECT_EQ(p.steps, 1);
  EXPECT_EQ(p.dropped, 0);
  EXPECT_EQ(p.lateness_ns, 0);
  EXPECT_EQ(steps_between(pacer, 1100 * kMs + kMs, 1200 * kMs, kMs), 10);
  // Whereas without the restart, the same resume would have been a 1 s stall: the bound runs
  // and the rest is dropped (this is what start() is there to prevent).
  fdm::rt::Pacer no_restart(kStep, kBound);
  no_restart.start(0);
  EXPECT_EQ(steps_between(no_restart, 0, 100 * kMs, kMs), 11);
  const fdm::rt::Pacer::Plan late = no_restart.plan(1100 * kMs);
  EXPECT_EQ(late.steps, 5);
  EXPECT_EQ(late.dropped, 95);  // due at 110, 120, ..., 1100 ms: 100, of which 5 run
}

}  // namespace
