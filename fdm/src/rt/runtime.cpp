#include "fdm/rt/runtime.h"

#include <pthread.h>
#include <sched.h>
#include <sys/prctl.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace fdm::rt {
namespace {

// Integration steps per cycle: frame_s / step_s, which must be a whole number.
int steps_per_frame(const RuntimeConfig& c, double step_s) {
  if (c.frame_s == 0.0) return 1;
  const double k = std::round(c.frame_s / step_s);
  if (!(k >= 1.0) || std::abs(c.frame_s / step_s - k) > 1e-9 * k || k > 1e6)
    throw std::invalid_argument("runtime: the frame must be a whole number of integration steps");
  return static_cast<int>(k);
}

// The catch-up bound in frames: as many as fit in max_lag_s of simulated time, at least one.
int catch_up_frames(const RuntimeConfig& c, double frame_s) {
  return std::max(1, static_cast<int>(std::floor(c.max_lag_s / frame_s + 1e-9)));
}

// What apply() rejects (and counts in the telemetry).
bool acceptable(const Command& c) {
  if (c.kind == Command::Kind::SetTimeAcceleration) return c.value >= 0.25 && c.value <= 16.0;
  if (c.kind == Command::Kind::ChangeVehicle) return c.vehicle != nullptr;
  return true;
}

// A moment is restored only into the vehicle it was taken from (the same numbers of states).
bool restorable(const Command& c, const Simulation& sim) {
  return misfit(sim, c.moment).empty();
}

std::int64_t seconds_to_ns(double s) { return static_cast<std::int64_t>(std::llround(s * 1e9)); }

}  // namespace

Runtime::Runtime(Simulation sim, RuntimeConfig config, Clock* clock)
    : sim_(std::move(sim)),
      config_(std::move(config)),
      clock_(clock ? *clock : monotonic_),
      steps_per_frame_(steps_per_frame(config_, sim_.step_s())),
      pacer_(sim_.step_s() * steps_per_frame_, catch_up_frames(config_, sim_.step_s() * steps_per_frame_)),
      commands_(config_.command_capacity) {
  if (config_.sample_capacity > 0) samples_ = std::make_unique<SpscRing<TrajectoryPoint>>(config_.sample_capacity);
  if (config_.record_capacity > 0) records_ = std::make_unique<SpscRing<StreamRecord>>(config_.record_capacity);
  if (config_.sample_every_steps == 0) config_.sample_every_steps = 1;
  if (!config_.log) config_.log = [](std::string_view line) { std::fprintf(stderr, "%.*s\n", int(line.size()), line.data()); };
  publish();  // readers see the initial state before the thread starts
}

Runtime::~Runtime() { stop(); }

void Runtime::start() {
  if (thread_.joinable()) return;
  shutdown_ = false;  // a runtime may be started again after stop()
  finished_.store(false, std::memory_order_relaxed);
  thread_ = std::thread([this] { run(); });
}

void Runtime::stop() {
  if (!thread_.joinable()) return;
  // A full queue is normally emptied by the thread within one sleep; but once the thread has
  // ended by itself (end_step) nothing pops any more, and the Shutdown is not needed.
  while (!finished_.load(std::memory_order_acquire) && !send(Command::shutdown())) std::this_thread::yield();
  thread_.join();
}

void Runtime::join() {
  if (thread_.joinable()) thread_.join();
}

bool Runtime::send(Command c) { return commands_.push(std::move(c)); }

void Runtime::choose_scheduling() {
  if (config_.realtime_priority) {
    sched_param sp{};
    sp.sched_priority = config_.fifo_priority;
    const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    if (err == 0) {
      config_.log("flightsim FDM thread: SCHED_FIFO priority " + std::to_string(config_.fifo_priority));
      return;
    }
    prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
    config_.log(std::string("flightsim FDM thread: SCHED_OTHER with 1 ns timer slack (SCHED_FIFO refused: ") +
                std::strerror(err) + ")");
    return;
  }
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
  config_.log("flightsim FDM thread: SCHED_OTHER with 1 ns timer slack (real-time priority not requested)");
}

void Runtime::run() {
  choose_scheduling();
  state_ = RunState::Running;
  pacer_.start(clock_.now_ns());
  if (!recorded_start_) {  // the moment and the state the recording starts from (serial 0)
    record_step();
    record_moment();
  }
  recorded_start_ = true;
  publish();
  const std::int64_t max_sleep_ns = seconds_to_ns(config_.max_sleep_s);
  while (!shutdown_) {
    // At most one queue's worth per cycle, so a flood of commands cannot stop the stepping.
    for (std::size_t n = 0; n < commands_.capacity() && !shutdown_; ++n) {
      auto c = commands_.pop();
      if (!c) break;
      apply(*c);
    }
    if (shutdown_) break;
    const std::int64_t now = clock_.now_ns();
    std::int64_t wake = now + max_sleep_ns;
    if (state_ == RunState::Running) {
      run_due_steps();
      if (shutdown_) break;  // reached end_step: no need to sleep again
      wake = std::min(wake, pacer_.next_deadline_ns());
    }
    clock_.sleep_until(wake);
  }
  state_ = RunState::Stopped;
  publish();
  finished_.store(true, std::memory_order_release);
}

void Runtime::apply(Command& c) {
  if (records_) record_command(c);  // before the switch: ChangeVehicle moves the vehicle out
  switch (c.kind) {
    case Command::Kind::Restore:
      if (!restorable(c, sim_)) {
        ++telemetry_.rejected_commands;
        break;
      }
      restore(sim_, c.moment);
      forget_motion();
      freezes_ = c.moment.freezes;
      fault_ = Fault{};
      if (state_ == RunState::Faulted) state_ = RunState::Running;
      pacer_.start(clock_.now_ns());
      record_moment();  // what the flight goes on from, for re-simulation
      break;
    case Command::Kind::RecordMoment:
      record_moment();
      break;
    case Command::Kind::Pause:
      if (state_ == RunState::Running) state_ = RunState::Paused;
      break;
    case Command::Kind::Resume:
      if (state_ == RunState::Paused) {
        state_ = RunState::Running;
        pacer_.start(clock_.now_ns());  // no catch-up for the time spent paused
      }
      break;
    case Command::Kind::Reset:
      sim_.reset();
      forget_motion();
      fault_ = Fault{};
      if (state_ == RunState::Faulted) state_ = RunState::Running;
      pacer_.start(clock_.now_ns());
      break;
    case Command::Kind::Reposition:
      sim_.reposition(c.initial);
      forget_motion();
      fault_ = Fault{};
      if (state_ == RunState::Faulted) state_ = RunState::Running;
      pacer_.start(clock_.now_ns());
      break;
    case Command::Kind::SetTimeAcceleration:
      if (acceptable(c))
        pacer_.set_time_acceleration(c.value, clock_.now_ns());
      else
        ++telemetry_.rejected_commands;
      break;
    case Command::Kind::SetFreezes:
      freezes_ = c.freezes;
      break;
    case Command::Kind::ChangeVehicle:
      // Rare and not on the hot path: the old vehicle may be freed here.
      if (acceptable(c))
        sim_.change_vehicle(std::move(c.vehicle));
      else
        ++telemetry_.rejected_commands;
      break;
    case Command::Kind::Shutdown:
      shutdown_ = true;
      break;
  }
  publish();
}

void Runtime::run_due_steps() {
  const Pacer::Plan plan = pacer_.plan(clock_.now_ns());
  if (plan.steps == 0) return;
  const auto k = static_cast<std::uint64_t>(steps_per_frame_);
  ++telemetry_.cycles;
  telemetry_.catch_up_steps += static_cast<std::uint64_t>(plan.steps - 1) * k;
  telemetry_.dropped_steps += static_cast<std::uint64_t>(plan.dropped) * k;
  lateness_hist_.record(plan.lateness_ns);
  const int steps = plan.steps * steps_per_frame_;
  for (int i = 0; i < steps; ++i) {
    const std::int64_t t0 = clock_.now_ns();
    const bool ok = integrate_one();
    const std::int64_t dt = clock_.now_ns() - t0;
    compute_hist_.record(dt);
    telemetry_.step_compute_last_ns = dt;
    if (!ok) break;
    if (config_.end_step != 0 && sim_.step_count() >= config_.end_step) {
      shutdown_ = true;
      break;
    }
  }
  publish();
}

bool Runtime::integrate_one() {
  const Controls inputs = inputs_.load();  // one consistent set for the whole step
  if (!integrate_step(sim_, inputs, freezes_, {config_.max_speed_mps, config_.max_rate_rps}, fault_)) {
    state_ = RunState::Faulted;
    record(FaultRecord{serial_, fault_});
    return false;
  }
  ++serial_;
  record_step();
  if (samples_ && sim_.step_count() % config_.sample_every_steps == 0 && !samples_->push(sample(sim_)))
    ++telemetry_.sample_overruns;
  return true;
}

void Runtime::record(const StreamRecord& r) {
  if (records_ && !records_->push(r)) ++telemetry_.record_overruns;
}

// Built in its slot of the ring (write_step): the state is copied once, not three times.
void Runtime::record_step() {
  if (!records_) return;
  const bool pushed = records_->push_with([this](StreamRecord& slot) { write_step(slot, serial_, sim_); });
  if (!pushed) ++telemetry_.record_overruns;
}

void Runtime::record_moment() {
  if (!records_) return;
  const bool pushed = records_->push_with([this](StreamRecord& slot) {
    MomentRecord& r = slot.emplace<MomentRecord>();
    r.serial = serial_;
    r.complete = capture(sim_, freezes_, r.moment);
  });
  if (!pushed) ++telemetry_.record_overruns;
}

void Runtime::record_command(const Command& c) {
  CommandRecord r;
  r.serial = serial_;
  r.kind = c.kind;
  r.accepted = c.kind == Command::Kind::Restore ? restorable(c, sim_) : acceptable(c);
  r.value = c.value;
  r.freezes = c.freezes;
  r.initial = to_plain(c.initial);
  if (c.vehicle) std::snprintf(r.vehicle_name.data(), r.vehicle_name.size(), "%s", c.vehicle->name().c_str());
  record(r);
}

void Runtime::publish() {
  Snapshot s;
  s.sequence = ++published_;
  s.step = sim_.step_count();
  s.time_s = sim_.time_s();
  s.run_state = state_;
  s.time_acceleration = pacer_.time_acceleration();
  s.freezes = freezes_;
  const RigidBodyState& st = sim_.state();
  for (int i = 0; i < 3; ++i) {
    s.pos_ecef_m[i] = st.pos_ecef_m[i];
    s.vel_body_mps[i] = st.vel_body_mps[i];
    s.omega_body_rps[i] = st.omega_body_rps[i];
  }
  s.att_ecef_wxyz = {st.att_ecef.w(), st.att_ecef.x(), st.att_ecef.y(), st.att_ecef.z()};
  s.controls = sim_.controls();
  s.surfaces = sim_.surfaces();
  s.instruments = instrument_data(sim_);
  s.sample = sample(sim_, s.instruments);
  check_limits(s.instruments);
  Telemetry& t = telemetry_;
  t.step_compute_p50_ns = compute_hist_.percentile(0.5);
  t.step_compute_p99_ns = compute_hist_.percentile(0.99);
  t.step_compute_max_ns = compute_hist_.max();
  t.lateness_p50_ns = lateness_hist_.percentile(0.5);
  t.lateness_p99_ns = lateness_hist_.percentile(0.99);
  t.lateness_max_ns = lateness_hist_.max();
  s.telemetry = t;
  s.fault = fault_;
  s.event_count = event_count_;
  s.recent_events = recent_events_;
  snapshot_.store(s);
}

void Runtime::raise(EventKind kind, double value, double limit) {
  recent_events_[event_count_ % kRecentEvents] = Event{kind, sim_.time_s(), value, limit};
  ++event_count_;
  record(EventRecord{serial_, Event{kind, sim_.time_s(), value, limit}});
}

void Runtime::check_limits(const InstrumentData& d) {
  const Limits& l = sim_.vehicle().limits();
  auto edge = [&](bool exceeded, bool& active, EventKind kind, double value, double limit) {
    if (exceeded && !active) raise(kind, value, limit);
    active = exceeded;
  };
  if (l.max_load_factor) edge(d.load_factor > *l.max_load_factor, over_g_, EventKind::OverG, d.load_factor, *l.max_load_factor);
  if (l.min_load_factor) edge(d.load_factor < *l.min_load_factor, under_g_, EventKind::UnderG, d.load_factor, *l.min_load_factor);
  if (l.never_exceed_ias_mps)
    edge(d.indicated_airspeed_mps > *l.never_exceed_ias_mps, overspeed_, EventKind::Overspeed,
         d.indicated_airspeed_mps, *l.never_exceed_ias_mps);
  const double descent_mps = -d.vertical_speed_mps;
  edge(d.height_above_ground_m < 0.0, below_ground_, EventKind::GroundImpact, descent_mps, 0.0);
  // A part of the airframe in the ground before the body origin is (with the origin already
  // below, that is the ground impact, reported once).
  const bool struck = d.structure_clearance_m < 0.0;
  if (struck && !structure_down_ && !below_ground_) raise(EventKind::StructureStrike, descent_mps, 0.0);
  structure_down_ = struck;
  // A touchdown: the sink rate just before the wheels met the ground (or now, if faster).
  const bool touching = d.wheels_on_ground > 0;
  if (touching && !touching_) {
    const double sink_mps = std::max(-last_vertical_speed_, descent_mps);
    const double limit_mps = sim_.vehicle().limits().max_touchdown_sink_mps.value_or(config_.crash_sink_rate_mps);
    if (sink_mps > limit_mps) raise(EventKind::HardLanding, sink_mps, limit_mps);
  }
  touching_ = touching;
  last_vertical_speed_ = d.vertical_speed_mps;
  // A strut beyond its stroke: the landing went past what the gear absorbs, whatever the sink.
  edge(d.bottomed_compression_m > 0.0, bottomed_, EventKind::StrutOverTravel, d.bottomed_compression_m, d.bottomed_stroke_m);
}

// No touchdown across a jump: the next publication starts the history afresh.
void Runtime::forget_motion() {
  touching_ = true;
  last_vertical_speed_ = 0.0;
}

}  // namespace fdm::rt
