#include "flightsim/input/digital_controls.h"

#include <algorithm>
#include <cmath>

namespace flightsim::input {
namespace {

using B = ButtonAction;

// Moves x toward `target` by at most `step` (never past it).
double approach(double x, double target, double step) {
  return x < target ? std::min(x + step, target) : std::max(x - step, target);
}

// A held direction moves the value at `rate`; with nothing held a spring (if any) pulls it back.
double ramp(double x, double dir, double rate, double spring, double dt, double lo, double hi) {
  if (dir != 0.0) return std::clamp(x + dir * rate * dt, lo, hi);
  return spring > 0.0 ? approach(x, 0.0, spring * dt) : x;
}

}  // namespace

double DigitalControls::rate_dir(ButtonAction up, ButtonAction down) const {
  return (held(up) ? 1.0 : 0.0) - (held(down) ? 1.0 : 0.0);
}

double DigitalControls::press(ButtonAction a) {
  const double notch = 1.0 / std::max(rates_.flap_notches, 1);
  switch (a) {
    case B::FlapsDown:
      c_.flaps = std::min(1.0, std::round(c_.flaps / notch + 1.0) * notch);
      return c_.flaps;
    case B::FlapsUp:
      c_.flaps = std::max(0.0, std::round(c_.flaps / notch - 1.0) * notch);
      return c_.flaps;
    case B::ParkingBrake:
      c_.parking_brake = !c_.parking_brake;
      return c_.parking_brake ? 1.0 : 0.0;
    case B::CentreControls:
      c_.pitch = c_.roll = c_.yaw = 0.0;
      return 0.0;
    default:
      return 0.0;
  }
}

void DigitalControls::advance(double dt) {
  const DigitalRates& r = rates_;
  c_.pitch = ramp(c_.pitch, rate_dir(B::PitchUp, B::PitchDown), r.pitch_per_s, 0.0, dt, -1.0, 1.0);
  c_.roll = ramp(c_.roll, rate_dir(B::RollRight, B::RollLeft), r.roll_per_s, r.recentre_per_s, dt, -1.0, 1.0);
  c_.yaw = ramp(c_.yaw, rate_dir(B::YawRight, B::YawLeft), r.yaw_per_s, r.recentre_per_s, dt, -1.0, 1.0);
  c_.throttle = ramp(c_.throttle, rate_dir(B::ThrottleUp, B::ThrottleDown), r.lever_per_s, 0.0, dt, 0.0, 1.0);
  c_.mixture = ramp(c_.mixture, rate_dir(B::MixtureRicher, B::MixtureLeaner), r.lever_per_s, 0.0, dt, 0.0, 1.0);
  c_.collective =
      ramp(c_.collective, rate_dir(B::CollectiveUp, B::CollectiveDown), r.lever_per_s, 0.0, dt, 0.0, 1.0);
  c_.pitch_trim = ramp(c_.pitch_trim, rate_dir(B::TrimUp, B::TrimDown), r.trim_per_s, 0.0, dt, -1.0, 1.0);
  const bool both = held(B::Brakes);
  c_.brake_left = both || held(B::BrakeLeft) ? 1.0 : 0.0;
  c_.brake_right = both || held(B::BrakeRight) ? 1.0 : 0.0;
}

}  // namespace flightsim::input
