#pragma once
// The mapping a device gets until the user saves one of their own.
//   controller (SDL game-controller layout): left stick roll and pitch, right stick x yaw,
//     triggers toe brakes, A/Y throttle down/up, B brakes, X parking brake, shoulders flaps
//     up/down, d-pad up/down trim nose down/up, d-pad left/right view, start pause, back reset;
//   flight stick: axis 0 roll, 1 pitch, then 2 yaw (twist) and 3 throttle (lever forward =
//     full), or 2 throttle on a stick with three axes;
//     trigger brakes, hat up/down trim nose down/up, hat left/right flaps up/down;
//   throttle quadrant: axis 0 throttle, 1 mixture, 2 collective (lever forward = full);
//     buttons 0/1 flaps up/down.
// Only the inputs a device has are bound (a two-axis stick gets roll and pitch only).
#include <string>

#include "flightsim/input/mapping.h"

namespace flightsim::input {

/// What SDL says a joystick is (SDL_JoystickType, reduced to what the defaults need).
enum class JoystickType { Unknown, FlightStick, Throttle, GameController, Other };

struct DeviceInfo {
  std::string guid;
  std::string name;
  DeviceKind kind = DeviceKind::Joystick;
  JoystickType type = JoystickType::Unknown;
  int axes = 0, buttons = 0, hats = 0;  // raw joystick counts
};

DeviceMapping default_mapping(const DeviceInfo& device);

}  // namespace flightsim::input
