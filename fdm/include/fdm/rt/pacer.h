#pragma once
// Fixed-step pacing against absolute deadlines, with bounded catch-up (pure logic, no clock).
//
// Simulated time advances in steps of `step_s`; at time acceleration k one step is due every
// step_s / k of wall time. Each cycle the loop asks how many steps are due at the current wall
// time: steps whose deadline has passed, at most `max_catch_up_steps` at once. When more are
// due (a stall longer than the bound) the surplus is dropped and counted, and the schedule is
// moved forward: simulated time then lags wall time by at most the bound and never runs ahead.
#include <cstdint>

namespace fdm::rt {

class Pacer {
 public:
  Pacer(double step_s, int max_catch_up_steps);

  /// Starts (or restarts, after a pause or a change of rate) the schedule at wall time `now_ns`:
  /// the first step is due at once.
  void start(std::int64_t now_ns);
  void set_time_acceleration(double factor, std::int64_t now_ns);  // 0.25 to 16
  double time_acceleration() const { return acceleration_; }

  struct Plan {
    int steps = 0;           // to run now, back to back
    std::int64_t dropped = 0;  // steps given up on this cycle
    std::int64_t lateness_ns = 0;  // how late the first due step is
  };
  /// The steps due at `now_ns`; advances the schedule past them.
  Plan plan(std::int64_t now_ns);

  /// Wall time at which the next step is due.
  std::int64_t next_deadline_ns() const { return next_ns_; }
  std::int64_t period_ns() const { return period_ns_; }
  int max_catch_up_steps() const { return max_catch_up_; }

 private:
  double step_s_;
  int max_catch_up_;
  double acceleration_ = 1.0;
  std::int64_t period_ns_;
  std::int64_t next_ns_ = 0;
};

}  // namespace fdm::rt
