#pragma once
// The time source of the real-time loop, injectable so the pacing logic can be tested
// deterministically. Times are nanoseconds on a monotonic clock.
#include <cstdint>

namespace fdm::rt {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual std::int64_t now_ns() = 0;
  /// Sleeps until the absolute time `deadline_ns` (returns at once if it has passed).
  virtual void sleep_until(std::int64_t deadline_ns) = 0;
};

/// CLOCK_MONOTONIC with clock_nanosleep(TIMER_ABSTIME): absolute deadlines, so sleeping never
/// accumulates drift.
class MonotonicClock final : public Clock {
 public:
  std::int64_t now_ns() override;
  void sleep_until(std::int64_t deadline_ns) override;
};

}  // namespace fdm::rt
