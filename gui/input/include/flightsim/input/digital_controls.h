#pragma once
// The controls that buttons and keys move: the keyboard's stick, pedals and levers, the brakes,
// the elevator trim, the flaps and the parking brake. Advanced with a fixed time step, so a
// given sequence of presses and steps always gives the same values.
//
// Rates (per second, full travel = 1 from centre or from 0):
//   pitch 1.0 and it stays where it was left (like a yoke held by the trim); roll and yaw 1.0
//   and they recentre at 2.0 once released (spring-loaded, as pilots expect);
//   centre_controls puts pitch, roll and yaw back to 0 at once;
//   throttle, mixture, collective 0.5, and they stay; trim 0.2 (end to end in 10 s), stays;
//   brakes are on while held; flaps move one notch (a third) per press; parking brake toggles.
#include <array>

#include "fdm/controls.h"
#include "flightsim/input/actions.h"

namespace flightsim::input {

struct DigitalRates {
  double pitch_per_s = 1.0;
  double roll_per_s = 1.0;
  double yaw_per_s = 1.0;
  double recentre_per_s = 2.0;
  double lever_per_s = 0.5;
  double trim_per_s = 0.2;
  int flap_notches = 3;  // positions above "up": 0, 1/3, 2/3, 1
};

class DigitalControls {
 public:
  explicit DigitalControls(DigitalRates rates = {}) : rates_(rates) {}

  /// A press (edge) of a once-per-press action; returns the state after it (flaps 0..1, parking
  /// brake 0/1, otherwise 0).
  double press(ButtonAction a);
  /// Whether a held action is held now (by any source: the caller ORs its sources).
  void set_held(ButtonAction a, bool held) { held_[static_cast<std::size_t>(a)] = held; }
  bool held(ButtonAction a) const { return held_[static_cast<std::size_t>(a)]; }
  void release_all() { held_.fill(false); }

  void advance(double dt_s);

  /// The values: pitch/roll/yaw/throttle/mixture/collective and brakes from keys and buttons,
  /// trim, flaps, parking brake.
  const fdm::Controls& values() const { return c_; }
  /// Start from these (for example the levers where a device left them).
  void set_values(const fdm::Controls& c) { c_ = c; }

 private:
  double rate_dir(ButtonAction up, ButtonAction down) const;

  DigitalRates rates_;
  std::array<bool, kButtonActionCount> held_{};
  fdm::Controls c_;
};

}  // namespace flightsim::input
