#include "flightsim/input/input_thread.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>

namespace flightsim::input {
namespace {

constexpr int kMaxCatchUpSteps = 10;

template <class... F>
struct Overload : F... {
  using F::operator()...;
};
template <class... F>
Overload(F...) -> Overload<F...>;

}  // namespace

namespace {
InputConfig checked(InputConfig c) {
  if (!(c.rate_hz >= 1.0 && c.rate_hz <= 10000.0))
    throw std::invalid_argument("input: rate_hz must be from 1 to 10000, not " + std::to_string(c.rate_hz));
  return c;
}
}  // namespace

InputThread::InputThread(InputConfig config)
    : config_(checked(std::move(config))),
      loaded_(load_mappings(config_.mapping_file)),
      engine_(loaded_.mappings, config_.rates, config_.levers),
      events_(config_.event_capacity),
      to_save_(loaded_.mappings) {
  status_.mapping_error = loaded_.error;
  status_.mapping_set_aside = loaded_.set_aside;
}

InputThread::~InputThread() { stop(); }

void InputThread::start() {
  if (thread_.joinable()) return;
  stop_.store(false);
  thread_ = std::thread([this] { run(); });
}

void InputThread::stop() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

void InputThread::post(Command c) {
  const std::lock_guard lock(mutex_);
  if (auto* m = std::get_if<DeviceMapping>(&c)) to_save_.set(*m);
  if (auto* r = std::get_if<Reset>(&c)) to_save_.reset(r->guid);
  pending_.push_back(std::move(c));
}

bool InputThread::save(std::string* error) {
  MappingSet copy;
  {
    const std::lock_guard lock(mutex_);
    copy = to_save_;
  }
  try {
    save_mappings(copy, config_.mapping_file);
    return true;
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return false;
  }
}

InputStatus InputThread::status() const {
  const std::lock_guard lock(mutex_);
  InputStatus s = status_;
  s.events_dropped = dropped_.load(std::memory_order_relaxed);
  return s;
}

void InputThread::apply(Command& c) {
  ControlMixer& mx = engine_.mixer();
  std::visit(Overload{[&](KeyDown& k) { mx.key_down(k.key, k.mods); }, [&](KeyUp& k) { mx.key_up(k.key); },
                      [&](ReleaseKeys&) { mx.release_keys(); }, [&](Values& v) { mx.set_values(v.controls); },
                      [&](DeviceMapping& m) { engine_.set_mapping(m); },
                      [&](Reset& r) { engine_.reset_mapping(r.guid); }, [&](Forget& f) { mx.forget(f.guid); }},
             c);
}

void InputThread::cycle(int steps) {
  std::vector<Command> commands;
  {
    const std::lock_guard lock(mutex_);
    commands.swap(pending_);
  }
  for (Command& c : commands) apply(c);
  engine_.poll();
  const double dt = 1.0 / config_.rate_hz;
  for (int i = 0; i < steps; ++i) engine_.step(dt);
  for (const ActionEvent& e : engine_.mixer().take_events())
    if (!events_.push(e)) dropped_.fetch_add(1, std::memory_order_relaxed);
  if (config_.publish) config_.publish(engine_.controls());
  const HeadPan pan = engine_.mixer().head_pan();
  look_x_.store(pan.x, std::memory_order_relaxed);
  look_y_.store(pan.y, std::memory_order_relaxed);

  std::vector<DeviceView> devices = engine_.devices();
  std::string warning = engine_.mixer().warning();
  const std::lock_guard lock(mutex_);
  status_.devices = std::move(devices);
  status_.controls = engine_.controls();
  status_.warning = std::move(warning);
  ++status_.cycles;
  status_.steps += static_cast<std::uint64_t>(steps);
}

void InputThread::run() {
  using clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(1.0 / config_.rate_hz));
  const auto start = clock::now();
  std::int64_t done = 0;  // steps run since start
  while (!stop_.load()) {
    const std::int64_t due = (clock::now() - start) / period + 1;
    const auto steps = static_cast<int>(std::clamp<std::int64_t>(due - done, 1, kMaxCatchUpSteps));
    cycle(steps);
    done = std::max(done + steps, due);  // steps beyond the catch-up bound are dropped
    std::this_thread::sleep_until(start + period * done);
  }
}

}  // namespace flightsim::input
