#include "fdm/record/player.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fdm/instruments.h"
#include "fdm/trajectory.h"

namespace fdm::record {
namespace {

template <std::size_t N>
std::array<double, N> lerp(const std::array<double, N>& a, const std::array<double, N>& b, double u) {
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = a[i] + u * (b[i] - a[i]);
  return out;
}

Eigen::Quaterniond quat(const std::array<double, 4>& wxyz) { return {wxyz[0], wxyz[1], wxyz[2], wxyz[3]}; }

// The state between frames a and b, a fraction u of the way (0 <= u < 1).
rt::PlainState between(const rt::PlainState& a, const rt::PlainState& b, double u) {
  rt::PlainState s = a;
  s.pos_ecef_m = lerp(a.pos_ecef_m, b.pos_ecef_m, u);
  s.vel_body_mps = lerp(a.vel_body_mps, b.vel_body_mps, u);
  s.omega_body_rps = lerp(a.omega_body_rps, b.omega_body_rps, u);
  const Eigen::Quaterniond q = quat(a.att_ecef_wxyz).slerp(u, quat(b.att_ecef_wxyz));  // shortest arc
  s.att_ecef_wxyz = {q.w(), q.x(), q.y(), q.z()};
  if (a.component_count == b.component_count)
    for (std::size_t i = 0; i < a.component_count; ++i) s.components[i] = a.components[i] + u * (b.components[i] - a.components[i]);
  return s;
}


}  // namespace

Player::Player(std::shared_ptr<const Recording> rec, Simulation derive) : rec_(std::move(rec)), derive_(std::move(derive)) {
  if (!rec_ || rec_->frame_count() == 0) throw std::invalid_argument("replay: the recording has no frames");
  collect_marks();
  publish();
}

void Player::collect_marks() {
  for (const auto& e : rec_->events) marks_.push_back({rec_->timeline_s(e.serial), to_string(e.event.kind)});
  for (const auto& f : rec_->faults) marks_.push_back({rec_->timeline_s(f.serial), std::string("fault: ") + f.fault.variable.data()});
  for (const auto& c : rec_->commands)
    if (c.kind == rt::Command::Kind::Reset || c.kind == rt::Command::Kind::Reposition || c.kind == rt::Command::Kind::Restore)
      marks_.push_back({rec_->timeline_s(c.serial), to_string(c.kind)});
  std::stable_sort(marks_.begin(), marks_.end(), [](const Mark& a, const Mark& b) { return a.time_s < b.time_s; });
}

void Player::play() {
  if (t_ >= duration_s()) t_ = 0.0;  // play at the end starts again
  playing_ = true;
  publish();
}

void Player::pause() {
  playing_ = false;
  publish();
}

bool Player::set_speed(double factor) {
  if (!(factor >= kMinSpeed && factor <= kMaxSpeed)) return false;
  speed_ = factor;
  publish();
  return true;
}

void Player::seek(double time_s) {
  t_ = std::clamp(std::isfinite(time_s) ? time_s : 0.0, 0.0, duration_s());
  publish();
}

void Player::step_frames(int n) {
  playing_ = false;
  const auto i = static_cast<std::ptrdiff_t>(frame_at(t_)) + n;
  const auto last = static_cast<std::ptrdiff_t>(rec_->frame_count()) - 1;
  seek(rec_->timeline_s(rec_->frame(static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(i, 0, last))).serial));
}

bool Player::jump_to_next_mark() {
  const auto it = std::upper_bound(marks_.begin(), marks_.end(), t_, [](double t, const Mark& m) { return t < m.time_s; });
  if (it == marks_.end()) return false;
  seek(it->time_s);
  return true;
}

bool Player::jump_to_previous_mark() {
  const auto it = std::lower_bound(marks_.begin(), marks_.end(), t_, [](const Mark& m, double t) { return m.time_s < t; });
  if (it == marks_.begin()) return false;
  seek(std::prev(it)->time_s);
  return true;
}

void Player::advance(double wall_dt_s) {
  if (playing_ && wall_dt_s > 0.0) {
    t_ = std::min(t_ + wall_dt_s * speed_, duration_s());
    if (t_ >= duration_s()) playing_ = false;
  }
  publish();
}

std::size_t Player::frame_at(double t) const {
  const double steps = std::floor(std::max(0.0, t) / rec_->header.step_s + 1e-9);  // a frame's own time lands on it
  return rec_->frame_at_serial(rec_->first_serial() + static_cast<std::uint64_t>(std::min(steps, 1e18)));
}

rt::Snapshot Player::snapshot_at(double t) const {
  const std::size_t i = frame_at(t);
  const Frame a = rec_->frame(i);
  const double step_s = rec_->header.step_s;
  double u = 0.0;
  rt::PlainState st = Recording::state(a);
  if (i + 1 < rec_->frame_count()) {
    const Frame b = rec_->frame(i + 1);
    const bool continuous = b.serial == a.serial + 1 && b.step == a.step + 1;  // no gap, reset or reposition
    u = std::clamp((t - rec_->timeline_s(a.serial)) / step_s, 0.0, 1.0);
    if (continuous && u > 0.0) st = between(st, Recording::state(b), u);
    else u = 0.0;
  }
  derive_.rewind_to(rt::from_plain(st), a.step);
  rt::Snapshot s;
  s.step = a.step;
  s.time_s = (static_cast<double>(a.step) + u) * step_s;
  s.run_state = playing_ ? rt::RunState::Running : rt::RunState::Paused;
  s.time_acceleration = speed_;
  s.pos_ecef_m = st.pos_ecef_m;
  s.att_ecef_wxyz = st.att_ecef_wxyz;
  s.vel_body_mps = st.vel_body_mps;
  s.omega_body_rps = st.omega_body_rps;
  s.controls = a.inputs;
  // The surfaces at the inputs' commands: a recording keeps the inputs, not the actuators' lag.
  s.surfaces = derive_.vehicle().flight_controls().commanded(a.inputs);
  s.instruments = instrument_data(derive_, a.inputs);  // the engine's readings at the recorded throttle
  s.sample = sample(derive_, s.instruments);
  s.sample.time_s = s.time_s;
  fill_history(s, a.serial);
  return s;
}

// Freezes, events and the fault as the live snapshot had them at `serial`.
void Player::fill_history(rt::Snapshot& s, std::uint64_t serial) const {
  for (const auto& c : rec_->commands) {
    if (c.serial > serial) break;
    if (c.kind == rt::Command::Kind::SetFreezes) s.freezes = c.freezes;
  }
  for (const auto& e : rec_->events) {
    if (e.serial > serial) break;
    s.recent_events[s.event_count % rt::kRecentEvents] = e.event;
    ++s.event_count;
  }
  for (const auto& f : rec_->faults)
    if (f.serial == serial) s.fault = f.fault;
}

void Player::publish() {
  rt::Snapshot s = snapshot_at(t_);
  s.sequence = ++published_;
  channel_.store(s);
}

MomentAt Player::moment() const {
  Simulation start = derive_;  // the recording's simulation; reset() puts it at the header's start
  start.reset();
  return moment_at(*rec_, std::move(start), frame_at(t_));
}

}  // namespace fdm::record
