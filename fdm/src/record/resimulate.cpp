#include "fdm/record/resimulate.h"

#include <cstring>

#include "fdm/rt/moment.h"
#include "fdm/rt/step.h"

namespace fdm::record {
namespace {

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The first field of the frame that differs from the simulation, bit for bit.
std::optional<Divergence> compare(const Recording& rec, const Frame& f, const Simulation& sim) {
  const rt::PlainState want = Recording::state(f), got = rt::to_plain(sim.state());
  Divergence d;
  d.serial = f.serial;
  d.time_s = static_cast<double>(f.step) * rec.header.step_s;
  auto differs = [&](const double* a, const double* b, int n, const char* name) {
    for (int i = 0; i < n; ++i)
      if (!same(a[i], b[i])) {
        d.variable = std::string(name) + "[" + std::to_string(i) + "]";
        d.recorded = a[i];
        d.resimulated = b[i];
        return true;
      }
    return false;
  };
  if (f.step != sim.step_count()) {
    d.variable = "step";
    d.recorded = static_cast<double>(f.step);
    d.resimulated = static_cast<double>(sim.step_count());
    return d;
  }
  if (want.component_count != got.component_count) {
    d.variable = "component count";
    d.recorded = want.component_count;
    d.resimulated = got.component_count;
    return d;
  }
  if (differs(want.pos_ecef_m.data(), got.pos_ecef_m.data(), 3, "pos_ecef_m") ||
      differs(want.att_ecef_wxyz.data(), got.att_ecef_wxyz.data(), 4, "att_ecef_wxyz") ||
      differs(want.vel_body_mps.data(), got.vel_body_mps.data(), 3, "vel_body_mps") ||
      differs(want.omega_body_rps.data(), got.omega_body_rps.data(), 3, "omega_body_rps") ||
      differs(want.components.data(), got.components.data(), static_cast<int>(want.component_count), "components"))
    return d;
  return std::nullopt;
}

// Walks the recording in serial order, applying what the FDM thread applied.
class Replayer {
 public:
  Replayer(const Recording& rec, Simulation& sim) : rec_(rec), sim_(sim) {}

  // What was recorded after step `serial` (and before the next), in order. False if something
  // cannot be re-run or did not happen again (then `incomplete` says what).
  bool apply_log(std::uint64_t serial, std::string& incomplete) {
    for (; next_ < rec_.log.size(); ++next_) {
      const rt::StreamRecord& r = rec_.log[next_];
      if (std::visit([](const auto& x) { return x.serial; }, r) > serial) break;
      if (const auto* c = std::get_if<rt::CommandRecord>(&r); c && !apply(*c, incomplete)) return false;
      if (const auto* f = std::get_if<rt::FaultRecord>(&r); f && !fault_again(*f, incomplete)) return false;
      if (const auto* m = std::get_if<rt::MomentRecord>(&r); m && restore_pending_) {
        restore_pending_ = false;
        if (!restore(*m, incomplete)) return false;
      }
    }
    return true;
  }

  // A recording that starts with a moment starts from it (one started in mid-flight needs it;
  // one started with the flight holds its initial state, which the simulation is already at).
  bool start(std::uint64_t first_serial, std::string& incomplete) {
    const auto* m = rec_.log.empty() ? nullptr : std::get_if<rt::MomentRecord>(&rec_.log.front());
    if (m && m->serial == first_serial) {
      ++next_;
      return restore(*m, incomplete);
    }
    if (first_serial == 0) return true;
    incomplete = "the recording does not start at the initial state (its first frame is step " +
                 std::to_string(first_serial) + ") and holds no complete moment to start from (a version 1 file)";
    return false;
  }

  bool restore(const rt::MomentRecord& m, std::string& incomplete) {
    const std::string why = m.complete ? rt::misfit(sim_, m.moment) : "the vehicle has more internal states than a recording holds";
    if (!why.empty()) {
      incomplete = "the moment after step " + std::to_string(m.serial) + " cannot be restored: " + why;
      return false;
    }
    rt::restore(sim_, m.moment);
    freezes_ = m.moment.freezes;
    return true;
  }

  const rt::Freezes& freezes() const { return freezes_; }

  bool apply(const rt::CommandRecord& c, std::string& incomplete) {
    if (!c.accepted) return true;
    switch (c.kind) {
      case rt::Command::Kind::Reset: sim_.reset(); break;
      case rt::Command::Kind::Reposition: sim_.reposition(rt::from_plain(c.initial)); break;
      case rt::Command::Kind::SetFreezes: freezes_ = c.freezes; break;
      case rt::Command::Kind::Restore: restore_pending_ = true; break;  // the moment record follows
      case rt::Command::Kind::ChangeVehicle:
        incomplete = "a change of vehicle (to \"" + std::string(c.vehicle_name.data()) + "\") after step " +
                     std::to_string(c.serial) + " cannot be re-run";
        return false;
      default: break;  // pause, resume, time acceleration, shutdown: pacing only
    }
    return true;
  }

  // The step that failed on the FDM thread fails again, on the same variable.
  bool fault_again(const rt::FaultRecord& f, std::string& incomplete) {
    rt::Fault again;
    if (!rt::integrate_step(sim_, f.fault.inputs, freezes_, rec_.header.limits, again) &&
        std::strcmp(again.variable.data(), f.fault.variable.data()) == 0)
      return true;
    incomplete = "the fault recorded after step " + std::to_string(f.serial) + " (" + f.fault.variable.data() +
                 ") did not happen again";
    return false;
  }

  // One step with the recorded inputs; false on a fault (which must have been recorded).
  bool step(const Frame& f, std::string& incomplete) {
    rt::Fault fault;
    if (rt::integrate_step(sim_, f.inputs, freezes_, rec_.header.limits, fault)) return true;
    incomplete = "the re-run faulted at step " + std::to_string(f.serial) + " (" + fault.variable.data() +
                 ") where the recording went on";
    return false;
  }

 private:
  const Recording& rec_;
  Simulation& sim_;
  rt::Freezes freezes_;
  std::size_t next_ = 0;
  bool restore_pending_ = false;
};

// Runs the recording from its start up to frame `last`, calling `at_frame(i, frame)` at each frame
// (false stops the walk). Returns why it stopped early, or empty.
template <class AtFrame>
std::string walk(const Recording& rec, Replayer& replay, std::size_t last, AtFrame&& at_frame) {
  std::string incomplete;
  if (rec.frame_count() == 0) return "the recording has no frames";
  if (!replay.start(rec.first_serial(), incomplete)) return incomplete;
  std::uint64_t prev = 0;
  for (std::size_t i = 0; i <= last && i < rec.frame_count(); ++i) {
    const Frame f = rec.frame(i);
    if (i > 0) {
      if (f.serial != prev + 1) return "steps " + std::to_string(prev + 1) + " to " + std::to_string(f.serial - 1) + " are missing";
      if (!replay.apply_log(prev, incomplete) || !replay.step(f, incomplete)) return incomplete;
    }
    if (!at_frame(i, f)) break;
    prev = f.serial;
  }
  return {};
}

}  // namespace

ResimulationResult resimulate(const Recording& rec, Simulation sim, const std::function<void(double)>& progress) {
  ResimulationResult out;
  Replayer replay(rec, sim);
  const std::size_t frames = rec.frame_count();
  out.incomplete = walk(rec, replay, frames, [&](std::size_t i, const Frame& f) {
    out.divergence = compare(rec, f, sim);
    if (out.divergence) return false;
    ++out.frames_checked;
    if (progress && i % 4096 == 0) progress(static_cast<double>(i) / static_cast<double>(frames));
    return true;
  });
  if (progress && out.identical()) progress(1.0);
  return out;
}

MomentAt moment_at(const Recording& rec, Simulation sim, std::size_t frame) {
  MomentAt out;
  if (frame >= rec.frame_count()) {
    out.error = "frame " + std::to_string(frame) + " is beyond the recording's " + std::to_string(rec.frame_count()) + " frames";
    return out;
  }
  Replayer replay(rec, sim);
  bool reached = false;
  out.error = walk(rec, replay, frame, [&](std::size_t i, const Frame&) { return !(reached = i == frame); });
  if (!out.error.empty()) return out;
  if (!reached) {
    out.error = "frame " + std::to_string(frame) + " could not be reached";
    return out;
  }
  rt::Moment m;
  if (!rt::capture(sim, replay.freezes(), m)) {
    out.error = "the vehicle has more internal states than a moment holds";
    return out;
  }
  out.moment = m;
  return out;
}

}  // namespace fdm::record
