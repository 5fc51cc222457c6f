#pragma once
// A Clock for deterministic tests: time only moves when the test (or the code under test)
// moves it, and sleep_until returns at once with the clock set to the deadline, so a Runtime
// driven by it runs as fast as the CPU allows and every wake-up happens exactly on time.
//
// A hook called from sleep_until (on the sleeping thread, i.e. the FDM thread of a Runtime)
// may return a later wake-up time than the deadline, which injects a stall of a known length,
// and may send commands at a known simulated moment.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <functional>
#include <utility>

#include "fdm/rt/clock.h"

namespace flightsim::test {

class FakeClock final : public fdm::rt::Clock {
 public:
  /// Called with the time sleep_until would wake at; returns the time it wakes at instead.
  using SleepHook = std::function<std::int64_t(std::int64_t wake_ns)>;

  explicit FakeClock(std::int64_t start_ns = 0, SleepHook hook = {}) : now_(start_ns), hook_(std::move(hook)) {}

  std::int64_t now_ns() override { return now_.load(std::memory_order_acquire); }

  void sleep_until(std::int64_t deadline_ns) override {
    std::int64_t wake = std::max(now_.load(std::memory_order_acquire), deadline_ns);
    if (hook_) wake = std::max(wake, hook_(wake));  // time never goes backwards
    sleeps_.fetch_add(1, std::memory_order_relaxed);
    now_.store(wake, std::memory_order_release);
  }

  /// For tests that drive time themselves (no thread sleeping on this clock).
  void advance(std::int64_t ns) { now_.fetch_add(ns, std::memory_order_acq_rel); }
  void set(std::int64_t ns) { now_.store(ns, std::memory_order_release); }
  std::uint64_t sleeps() const { return sleeps_.load(std::memory_order_relaxed); }

 private:
  std::atomic<std::int64_t> now_;
  std::atomic<std::uint64_t> sleeps_{0};
  SleepHook hook_;  // set before any thread uses the clock, never changed
};

inline constexpr std::int64_t kMs = 1'000'000;  // nanoseconds per millisecond

}  // namespace flightsim::test
