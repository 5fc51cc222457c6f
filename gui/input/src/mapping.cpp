#include "flightsim/input/mapping.h"

#include <array>
#include <cctype>

namespace flightsim::input {
namespace {

// The order of SDL_GameControllerAxis and SDL_GameControllerButton (checked against SDL's own
// names in the SDL layer, sdl_devices.cpp).
constexpr std::array<std::string_view, kControllerAxisCount> kAxisNames = {
    "leftx", "lefty", "rightx", "righty", "lefttrigger", "righttrigger"};
constexpr std::array<std::string_view, kControllerButtonCount> kButtonNames = {
    "a", "b", "x", "y", "back", "guide", "start", "leftstick", "rightstick", "leftshoulder", "rightshoulder",
    "dpup", "dpdown", "dpleft", "dpright", "misc1", "paddle1", "paddle2", "paddle3", "paddle4", "touchpad"};

template <std::size_t N>
std::optional<int> index_of(const std::array<std::string_view, N>& names, std::string_view s) {
  for (std::size_t i = 0; i < N; ++i)
    if (names[i] == s) return static_cast<int>(i);
  return std::nullopt;
}

template <std::size_t N>
std::string_view at(const std::array<std::string_view, N>& names, int i) {
  return i >= 0 && static_cast<std::size_t>(i) < N ? names[static_cast<std::size_t>(i)] : std::string_view{};
}

}  // namespace

std::string_view controller_axis_name(int axis) { return at(kAxisNames, axis); }
std::string_view controller_button_name(int button) { return at(kButtonNames, button); }
std::optional<int> controller_axis_from_name(std::string_view s) { return index_of(kAxisNames, s); }
std::optional<int> controller_button_from_name(std::string_view s) { return index_of(kButtonNames, s); }

std::string_view name(DeviceKind k) { return k == DeviceKind::Controller ? "controller" : "joystick"; }

std::string_view name(HatDirection d) {
  switch (d) {
    case HatDirection::Up: return "up";
    case HatDirection::Right: return "right";
    case HatDirection::Down: return "down";
    case HatDirection::Left: return "left";
  }
  return {};
}

std::optional<HatDirection> hat_direction_from_name(std::string_view s) {
  for (HatDirection d : {HatDirection::Up, HatDirection::Right, HatDirection::Down, HatDirection::Left})
    if (name(d) == s) return d;
  return std::nullopt;
}

bool is_valid_guid(std::string_view s) {
  if (s.size() != 32) return false;
  for (char c : s)
    if (!std::isxdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

}  // namespace flightsim::input
