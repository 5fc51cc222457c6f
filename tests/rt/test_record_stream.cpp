// The runtime's per-step stream for a recorder (fdm/rt/step_record.h): every step with the
// inputs it used, every command with the step at which it was applied, events, in order; losses
// counted when nobody reads; and no allocation on the FDM thread while it steps and records.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <variant>

#include "fake_clock.h"
#include "fdm/rt/runtime.h"
#include "test_bodies.h"

// Allocations per thread, for the test that the FDM thread's hot path allocates nothing. Not
// inlined: GCC 12 at -O2 inlines them into std::allocator and then takes the malloc/free pair
// for a mismatched new/delete (-Wmismatched-new-delete).
namespace {
thread_local std::uint64_t t_allocations = 0;
}
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
[[gnu::noinline]] void* operator new(std::size_t n) {
  ++t_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

using fdm::rt::Command;
using fdm::rt::Runtime;
using fdm::rt::StreamRecord;
using flightsim::test::FakeClock;

fdm::rt::RuntimeConfig config(std::uint64_t end_step, std::size_t capacity) {
  fdm::rt::RuntimeConfig c;
  c.realtime_priority = false;
  c.max_sleep_s = flightsim::test::kStep;
  c.end_step = end_step;
  c.record_capacity = capacity;
  c.log = [](std::string_view) {};
  return c;
}

std::uint64_t serial_of(const StreamRecord& r) {
  return std::visit([](const auto& x) { return x.serial; }, r);
}

// Inputs numbered by the step they are set after, commands at known steps, all from the FDM
// thread's own sleep hook: the stream must say exactly that.
TEST(RecordStream, EveryStepWithItsInputsAndEveryCommandWithItsStep) {
  Runtime* rt = nullptr;
  std::uint64_t last_step = 0;
  bool reset_sent = false;
  FakeClock clock(0, [&](std::int64_t wake) {
    const std::uint64_t s = rt->snapshot().step;
    if (s > 1000) rt->send(Command::shutdown());  // a runaway (a failing test) still ends
    if (s != last_step || s == 0) {
      fdm::Controls c;
      c.pitch = static_cast<double>(s) / 64.0;  // the inputs of the steps after step s
      rt->set_inputs(c);
      if (s == 10 && !reset_sent) reset_sent = rt->send(Command::reset());
      if (s == 5 && !reset_sent) rt->send(Command::time_acceleration(2.0));
    }
    last_step = s;
    return wake;
  });
  Runtime runtime(flightsim::test::simulation(flightsim::test::vehicle("body", 2.0)), config(15, 256), &clock);
  rt = &runtime;
  runtime.start();
  runtime.join();

  std::vector<StreamRecord> records;
  while (auto r = runtime.next_record()) records.push_back(*r);
  std::uint64_t expected_serial = 0, commands = 0;
  double expected_pitch = 0.0;
  for (const auto& r : records) {
    if (const auto* s = std::get_if<fdm::rt::StepRecord>(&r)) {
      EXPECT_EQ(s->serial, expected_serial);  // the start (0), then one record per step
      EXPECT_EQ(s->inputs.pitch, s->serial == 0 ? 0.0 : expected_pitch) << "step " << s->serial;
      EXPECT_EQ(s->step, s->serial <= 10 ? s->serial : s->serial - 10);  // the reset after step 10
      expected_pitch = static_cast<double>(s->step) / 64.0;
      ++expected_serial;
    } else if (const auto* c = std::get_if<fdm::rt::CommandRecord>(&r)) {
      ++commands;
      EXPECT_EQ(c->serial, c->kind == Command::Kind::Reset ? 10u : 5u);
      EXPECT_EQ(c->serial + 1, expected_serial);  // it comes after the step it followed
    }
  }
  EXPECT_EQ(expected_serial, 26u);  // 0, then 10 steps, then 15 after the reset
  EXPECT_EQ(commands, 2u);
  EXPECT_EQ(runtime.snapshot().telemetry.record_overruns, 0u);
}

TEST(RecordStream, ARecorderThatFallsBehindLosesRecordsAndTheyAreCounted) {
  FakeClock clock;
  Runtime rt(flightsim::test::simulation(flightsim::test::vehicle("body", 2.0)), config(20, 5), &clock);
  rt.start();
  rt.join();
  // 22 records (the start's state and moment, 20 steps), 5 kept: serials 0, 0, 1, 2, 3.
  EXPECT_EQ(rt.snapshot().telemetry.record_overruns, 17u);
  for (std::uint64_t i = 0; i < 5; ++i) {
    const auto r = rt.next_record();
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(serial_of(*r), i == 0 ? 0 : i - 1);
    EXPECT_EQ(std::holds_alternative<fdm::rt::MomentRecord>(*r), i == 1);
  }
  EXPECT_FALSE(rt.next_record().has_value());
}

TEST(RecordStream, AGroundImpactIsInTheStreamAfterItsStep) {
  fdm::InitialConditions ic = flightsim::test::start_ic();
  ic.position.height_m = 1.0;
  ic.vel_ned_mps = {0.0, 0.0, 10.0};
  FakeClock clock;
  Runtime rt(flightsim::test::simulation(flightsim::test::vehicle("falling", 2.0), ic), config(30, 64), &clock);
  rt.start();
  rt.join();
  std::uint64_t last_step = 0;
  int events = 0;
  while (auto r = rt.next_record()) {
    if (const auto* s = std::get_if<fdm::rt::StepRecord>(&*r)) last_step = s->serial;
    if (const auto* e = std::get_if<fdm::rt::EventRecord>(&*r)) {
      ++events;
      EXPECT_EQ(e->event.kind, fdm::rt::EventKind::GroundImpact);
      EXPECT_EQ(e->serial, last_step);
      EXPECT_NEAR(e->event.time_s, static_cast<double>(last_step) * flightsim::test::kStep, 1e-12);
    }
  }
  EXPECT_EQ(events, 1);
}

// Between two wake-ups the FDM thread applies commands, steps, records and publishes; once the
// first cycles are done (the thread's own set-up), none of that allocates.
TEST(RecordStream, TheFdmThreadAllocatesNothingWhileItStepsAndRecords) {
  std::array<std::uint64_t, 64> seen{};
  std::size_t wakes = 0;
  FakeClock clock(0, [&](std::int64_t wake) {
    if (wakes < seen.size()) seen[wakes++] = t_allocations;  // no allocation here: a fixed array
    return wake;
  });
  Runtime rt(flightsim::test::simulation(flightsim::test::vehicle("body", 2.0)), config(60, 256), &clock);
  rt.start();
  rt.join();
  ASSERT_GE(wakes, 50u);
  EXPECT_EQ(seen[wakes - 1], seen[2]) << "allocations on the FDM thread while stepping";
  std::size_t records = 0;
  while (rt.next_record()) ++records;
  EXPECT_EQ(records, 62u);  // it did record: the start's state and moment, and 60 steps
}

}  // namespace
