#include "fdm/rt/pacer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdm::rt {
namespace {
std::int64_t period_of(double step_s, double acceleration) {
  return std::max<std::int64_t>(1, std::llround(step_s * 1e9 / acceleration));
}
}  // namespace

Pacer::Pacer(double step_s, int max_catch_up_steps)
    : step_s_(step_s), max_catch_up_(max_catch_up_steps), period_ns_(period_of(step_s, 1.0)) {
  if (!(step_s > 0.0)) throw std::invalid_argument("pacer: the step must be positive");
  if (max_catch_up_steps < 1) throw std::invalid_argument("pacer: the catch-up bound must be at least one step");
}

void Pacer::start(std::int64_t now_ns) { next_ns_ = now_ns; }

void Pacer::set_time_acceleration(double factor, std::int64_t now_ns) {
  if (!(factor >= 0.25 && factor <= 16.0))
    throw std::invalid_argument("pacer: time acceleration must be between 0.25 and 16");
  acceleration_ = factor;
  period_ns_ = period_of(step_s_, factor);
  next_ns_ = now_ns + period_ns_;  // the step just run counts; the next comes at the new rate
}

Pacer::Plan Pacer::plan(std::int64_t now_ns) {
  Plan p;
  if (now_ns < next_ns_) return p;  // never ahead of wall time
  p.lateness_ns = now_ns - next_ns_;
  const std::int64_t due = p.lateness_ns / period_ns_ + 1;
  p.steps = static_cast<int>(std::min<std::int64_t>(due, max_catch_up_));
  p.dropped = due - p.steps;
  next_ns_ += due * period_ns_;  // dropped steps are skipped: the schedule moves on with wall time
  return p;
}

}  // namespace fdm::rt
