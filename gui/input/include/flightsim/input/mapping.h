#pragma once
// How one device's axes, buttons and hats drive actions. A mapping belongs to a device model,
// identified by its SDL GUID (32 hex digits): two sticks of the same model share it.
//
// A "controller" is a device SDL knows as a game controller: its inputs are then named by SDL's
// standard layout (leftx, a, dpup, ...) whatever the hardware, and indices below are
// SDL_GameControllerAxis / SDL_GameControllerButton values. A "joystick" is anything else
// (flight stick, throttle, pedals): its inputs are raw axis, button and hat indices.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "flightsim/input/actions.h"
#include "flightsim/input/axis_curve.h"

namespace flightsim::input {

enum class DeviceKind { Joystick, Controller };

/// Hat directions, the bit values of SDL_HAT_UP etc.
enum class HatDirection : unsigned { Up = 1, Right = 2, Down = 4, Left = 8 };

struct AxisBinding {
  int axis = 0;
  AxisAction action = AxisAction::Pitch;
  AxisCalibration calibration;
  AxisCurve curve;
  bool operator==(const AxisBinding&) const = default;
};

struct ButtonBinding {
  int button = 0;
  ButtonAction action = ButtonAction::Brakes;
  bool operator==(const ButtonBinding&) const = default;
};

struct HatBinding {
  int hat = 0;
  HatDirection direction = HatDirection::Up;
  ButtonAction action = ButtonAction::TrimDown;
  bool operator==(const HatBinding&) const = default;
};

struct DeviceMapping {
  std::string guid;  // 32 lower-case hex digits
  std::string name;  // for people reading the file; not used to match
  DeviceKind kind = DeviceKind::Joystick;
  std::vector<AxisBinding> axes;
  std::vector<ButtonBinding> buttons;
  std::vector<HatBinding> hats;
  bool operator==(const DeviceMapping&) const = default;
};

/// Largest index accepted for an axis, button or hat of a joystick.
inline constexpr int kMaxJoystickInput = 127;
/// SDL's game-controller layout (SDL 2.26: SDL_CONTROLLER_AXIS_MAX, SDL_CONTROLLER_BUTTON_MAX).
inline constexpr int kControllerAxisCount = 6;
inline constexpr int kControllerButtonCount = 21;

/// SDL's names for the controller inputs ("leftx", "righttrigger", "a", "dpup", ...).
std::string_view controller_axis_name(int axis);
std::string_view controller_button_name(int button);
std::optional<int> controller_axis_from_name(std::string_view s);
std::optional<int> controller_button_from_name(std::string_view s);

std::string_view name(DeviceKind k);
std::string_view name(HatDirection d);
std::optional<HatDirection> hat_direction_from_name(std::string_view s);

/// True for 32 hex digits (either case).
bool is_valid_guid(std::string_view s);

}  // namespace flightsim::input
