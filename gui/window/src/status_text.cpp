#include "flightsim/window/status_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace flightsim::window {
namespace {

constexpr double kKnotMps = 0.514444;
constexpr double kFootM = 0.3048;

template <typename... A>
std::string format(const char* f, A... a) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, a...);
  return buf;
}

const char* state_name(fdm::rt::RunState r) {
  switch (r) {
    case fdm::rt::RunState::Starting: return "starting";
    case fdm::rt::RunState::Running: return "running";
    case fdm::rt::RunState::Paused: return "PAUSED";
    case fdm::rt::RunState::Faulted: return "FAULT";
    case fdm::rt::RunState::Stopped: return "stopped";
  }
  return "?";
}

}  // namespace

std::string sim_time_text(double t_s) {
  const double t = std::max(0.0, t_s);
  const int h = static_cast<int>(t / 3600.0), m = static_cast<int>(std::fmod(t, 3600.0) / 60.0);
  const double s = std::fmod(t, 60.0);
  return h > 0 ? format("%d:%02d:%04.1f", h, m, s) : format("%d:%04.1f", m, s);
}

std::string fdm_status_text(const fdm::rt::Snapshot& s, double steps_per_s) {
  const fdm::rt::Telemetry& t = s.telemetry;
  const std::string rate = s.run_state == fdm::rt::RunState::Running ? format("FDM %.0f Hz", steps_per_s)
                                                                     : format("FDM %s", state_name(s.run_state));
  return rate + format(" · late p99 %.2f ms · dropped %llu · x%g", t.lateness_p99_ns * 1e-6,
                       static_cast<unsigned long long>(t.dropped_steps), s.time_acceleration);
}

std::string fault_text(const fdm::rt::Fault& f) {
  const fdm::Controls& c = f.inputs;
  return format(
      "The flight dynamics stopped at t = %.3f s (step %llu): %s became %g.\n\n"
      "The last good state is kept and shown. The inputs of that step were: pitch %.3g, roll %.3g, "
      "yaw %.3g, throttle %.3g, flaps %.3g.\n\nReset starts the flight again; Reposition starts it "
      "somewhere else.",
      f.time_s, static_cast<unsigned long long>(f.step), f.variable.data(), f.value, c.pitch, c.roll, c.yaw,
      c.throttle, c.flaps);
}

std::string event_text(const fdm::rt::Event& e) {
  switch (e.kind) {
    case fdm::rt::EventKind::OverG:
      return format("Over-g at t = %.1f s: load factor %.2f g (limit %.2f g).", e.time_s, e.value, e.limit);
    case fdm::rt::EventKind::UnderG:
      return format("Negative-g limit at t = %.1f s: load factor %.2f g (limit %.2f g).", e.time_s, e.value, e.limit);
    case fdm::rt::EventKind::Overspeed:
      return format("Overspeed at t = %.1f s: %.0f KIAS (never exceed %.0f KIAS).", e.time_s, e.value / kKnotMps,
                    e.limit / kKnotMps);
    case fdm::rt::EventKind::GroundImpact:
      return format("Crash at t = %.1f s: the aircraft hit the ground descending at %.1f m/s.", e.time_s, e.value);
    case fdm::rt::EventKind::HardLanding:
      return format("Hard landing at t = %.1f s: touched down sinking at %.1f m/s (%.0f ft/min; the gear takes %.1f m/s).",
                    e.time_s, e.value, e.value / kFootM * 60.0, e.limit);
    case fdm::rt::EventKind::StructureStrike:
      return format("Crash at t = %.1f s: the airframe struck the ground descending at %.1f m/s.", e.time_s, e.value);
    case fdm::rt::EventKind::StrutOverTravel:
      return format("Crash at t = %.1f s: a landing-gear strut bottomed out (compressed %.0f mm; its stroke is %.0f mm).",
                    e.time_s, e.value * 1e3, e.limit * 1e3);
    default:  // a kind added to the FDM later: named by its value and limit
      return format("Crash at t = %.1f s: %.3g beyond the limit of %.3g.", e.time_s, e.value, e.limit);
  }
}

// Everything but the limit warnings ends the flight.
bool is_crash(const fdm::rt::Event& e) {
  using K = fdm::rt::EventKind;
  return e.kind != K::OverG && e.kind != K::UnderG && e.kind != K::Overspeed;
}

}  // namespace flightsim::window
