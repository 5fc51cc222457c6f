#pragma once
// The pilot's inputs, normalized: what the cockpit controls are set to. Every FDM step uses one
// consistent set. Vehicles map them to surface deflections, throttle and so on through their
// own data; a vehicle without controls ignores them.

namespace fdm {

struct Controls {
  double pitch = 0.0;        // -1 (stick forward, nose down) .. +1 (stick back)
  double roll = 0.0;         // -1 (left) .. +1 (right)
  double yaw = 0.0;          // -1 (left pedal) .. +1 (right pedal)
  double throttle = 0.0;     // 0 .. 1
  double mixture = 1.0;      // 0 (cut-off) .. 1 (full rich)
  double collective = 0.0;   // 0 (down) .. 1 (up)
  double brake_left = 0.0;   // 0 .. 1
  double brake_right = 0.0;  // 0 .. 1
  double flaps = 0.0;        // 0 (up) .. 1 (full)
  double pitch_trim = 0.0;   // -1 .. +1
  bool parking_brake = false;
  int magnetos = 3;          // 0 off, 1 left, 2 right, 3 both
  bool starter = false;      // starter motor engaged
};

}  // namespace fdm
