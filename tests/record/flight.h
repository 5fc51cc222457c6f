#pragma once
// A flight to record, on a fake clock: the test body with a component that has a state (a
// spool lagging the throttle) and forces from the pilot's inputs, flown through a script of
// inputs and commands sent at known steps from the FDM thread itself (the clock's sleep hook),
// so the same flight comes out on every run however the machine is loaded.
#include <chrono>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <thread>

#include "fake_clock.h"
#include "fdm/record/format.h"
#include "fdm/record/sink.h"
#include "fdm/record/writer.h"
#include "fdm/rt/runtime.h"
#include "test_bodies.h"

namespace flightsim::test {

/// Thrust from a spool that follows the throttle with a 0.5 s lag; roll and pitch moments from
/// the stick; a NaN force above 95 % throttle (the injected fault).
class SpoolAndStick final : public fdm::ForceModel {
 public:
  std::size_t continuous_state_count() const override { return 1; }
  void initialize(std::span<double> continuous, std::span<double>) const override { continuous[0] = 0.0; }
  fdm::ForcesMoments compute_with_state(const fdm::FlightConditions& c, std::span<const double> x,
                                        std::span<const double>, std::span<double> x_dot) const override {
    x_dot[0] = (100.0 * c.controls.throttle - x[0]) / 0.5;
    fdm::ForcesMoments f;
    f.force_body_N.x() = 0.05 * x[0];
    if (c.controls.throttle > 0.95) f.force_body_N.x() = std::numeric_limits<double>::quiet_NaN();
    f.moment_body_Nm = Eigen::Vector3d(0.01 * c.controls.roll, 0.01 * c.controls.pitch, 0.0);
    return f;
  }
};

inline std::shared_ptr<const fdm::Vehicle> spool_vehicle(const std::string& name = "spool body") {
  std::vector<std::unique_ptr<fdm::ForceModel>> m;
  m.push_back(std::make_unique<SpoolAndStick>());
  return vehicle(name, 2.0, std::move(m));
}

/// The header of a flight of simulation(v) (test_bodies.h) on a runtime with `cfg`.
inline fdm::record::RecordingHeader header_of_test_flight(const fdm::rt::RuntimeConfig& cfg = {}) {
  fdm::record::RecordingHeader h;
  h.aircraft = "spool body";
  h.initial = fdm::rt::to_plain(start_ic());
  h.step_s = kStep;
  h.frame_s = kStep;
  h.limits = {cfg.max_speed_mps, cfg.max_rate_rps};
  return h;
}

/// What to do when the flight reaches a step: set inputs, send commands.
using Script = std::multimap<std::uint64_t, std::function<void(fdm::rt::Runtime&)>>;

/// Flies `script` for `end_serial` steps on a fake clock and returns every record of the stream.
/// Script entries run once, when the FDM thread is about to sleep after reaching their step
/// (counted in serials: steps integrated, whatever resets happen), one entry per sleep: two
/// entries at the same step (pause, then resume) are a cycle apart.
inline std::vector<fdm::rt::StreamRecord> fly(std::shared_ptr<const fdm::Vehicle> v, const Script& script,
                                              std::uint64_t end_serial) {
  fdm::rt::Runtime* rt = nullptr;
  std::uint64_t serial = 0;  // FDM thread only (the hook)
  std::vector<fdm::rt::StreamRecord> out;  // FDM thread only (the hook), read after join
  auto next = script.begin();
  std::uint64_t sleeps = 0;
  FakeClock clock(0, [&](std::int64_t wake) {
    if (++sleeps > 100 * end_serial + 1000) rt->send(fdm::rt::Command::shutdown());  // stuck: end, and fail
    while (auto r = rt->next_record()) {  // drained on the FDM thread: the test needs no second thread
      if (const auto* s = std::get_if<fdm::rt::StepRecord>(&*r)) serial = s->serial;
      out.push_back(*r);
    }
    if (next != script.end() && next->first <= serial) (next++)->second(*rt);
    if (serial >= end_serial) rt->send(fdm::rt::Command::shutdown());
    return wake;
  });
  fdm::rt::RuntimeConfig cfg;
  cfg.realtime_priority = false;
  cfg.record_capacity = 1024;
  cfg.log = [](std::string_view) {};
  fdm::rt::Runtime runtime(simulation(std::move(v)), cfg, &clock);
  rt = &runtime;
  runtime.start();
  runtime.join();
  while (auto r = runtime.next_record()) out.push_back(*r);
  return out;
}

/// The recording of `records` as the reader returns it.
inline fdm::record::Recording recording_of(const fdm::record::RecordingHeader& h,
                                           const std::vector<fdm::rt::StreamRecord>& records) {
  fdm::record::MemorySink sink;
  fdm::record::RecordingWriter w(sink, h);
  for (std::size_t i = 0; i < records.size(); ++i) {
    w.add(records[i]);
    if (i % 100 == 99) w.seal();
  }
  w.add(fdm::record::EndRecord{records.empty() ? 0 : std::visit([](const auto& r) { return r.serial; }, records.back()), 0});
  w.seal();
  return fdm::record::parse_recording(sink.bytes(), "test.flrec");
}

inline fdm::Controls stick(double pitch, double roll, double throttle) {
  fdm::Controls c;
  c.pitch = pitch;
  c.roll = roll;
  c.throttle = throttle;
  return c;
}

}  // namespace flightsim::test
