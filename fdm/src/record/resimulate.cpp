#include "fdm/record/resimulate.h"

#include <cstring>

#include "fdm/rt/step.h"

namespace fdm::record {
namespace {

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The first field of the frame that differs from the simulation, bit for bit.
std::optional<Divergence> compare(const Recording& rec, const Frame& f, const Simulation& sim) {
  const rt::PlainState want = rec.state(f), got = rt::to_plain(sim.state());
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
    }
    return true;
  }

  bool apply(const rt::CommandRecord& c, std::string& incomplete) {
    if (!c.accepted) return true;
    switch (c.kind) {
      case rt::Command::Kind::Reset: sim_.reset(); break;
      case rt::Command::Kind::Reposition: sim_.reposition(rt::from_plain(c.initial)); break;
      case rt::Command::Kind::SetFreezes: freezes_ = c.freezes; break;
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
};

}  // namespace

ResimulationResult resimulate(const Recording& rec, Simulation sim, const std::function<void(double)>& progress) {
  ResimulationResult out;
  if (rec.frames.empty()) {
    out.incomplete = "the recording has no frames";
    return out;
  }
  if (rec.frames.front().serial != 0) {
    out.incomplete = "the recording does not start at the initial state (its first frame is step " +
                     std::to_string(rec.frames.front().serial) + ")";
    return out;
  }
  Replayer replay(rec, sim);
  for (std::size_t i = 0; i < rec.frames.size(); ++i) {
    const Frame& f = rec.frames[i];
    if (i > 0) {
      const std::uint64_t prev = rec.frames[i - 1].serial;
      if (f.serial != prev + 1) {
        out.incomplete = "steps " + std::to_string(prev + 1) + " to " + std::to_string(f.serial - 1) + " are missing";
        return out;
      }
      if (!replay.apply_log(prev, out.incomplete) || !replay.step(f, out.incomplete)) return out;
    }
    out.divergence = compare(rec, f, sim);
    if (out.divergence) return out;
    ++out.frames_checked;
    if (progress && i % 4096 == 0) progress(static_cast<double>(i) / static_cast<double>(rec.frames.size()));
  }
  if (progress) progress(1.0);
  return out;
}

}  // namespace fdm::record
