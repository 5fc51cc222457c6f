#include "flightsim/input/actions.h"

#include <array>

namespace flightsim::input {
namespace {

constexpr std::array<std::string_view, kAxisActionCount> kAxisNames = {
    "pitch", "roll", "yaw", "throttle", "mixture", "collective", "brake_left", "brake_right"};

constexpr std::array<std::string_view, kButtonActionCount> kButtonNames = {
    "pitch_down", "pitch_up", "roll_left", "roll_right", "yaw_left", "yaw_right", "centre_controls",
    "throttle_up", "throttle_down", "mixture_richer", "mixture_leaner", "collective_up", "collective_down",
    "brakes", "brake_left", "brake_right", "parking_brake",
    "flaps_up", "flaps_down", "trim_up", "trim_down",
    "view_next", "pause", "reset", "record", "time_faster", "time_slower",
    "look_left", "look_right", "look_up", "look_down"};

template <class E, std::size_t N>
std::optional<E> find(const std::array<std::string_view, N>& names, std::string_view s) {
  for (std::size_t i = 0; i < N; ++i)
    if (names[i] == s) return static_cast<E>(i);
  return std::nullopt;
}

}  // namespace

bool is_bipolar(AxisAction a) { return a == AxisAction::Pitch || a == AxisAction::Roll || a == AxisAction::Yaw; }

bool is_held(ButtonAction a) {
  using B = ButtonAction;
  switch (a) {
    case B::CentreControls: case B::ParkingBrake: case B::FlapsUp: case B::FlapsDown:
    case B::ViewNext: case B::Pause: case B::Reset: case B::Record: case B::TimeFaster: case B::TimeSlower:
      return false;
    default:
      return true;
  }
}

bool is_event(ButtonAction a) { return !is_held(a) && a != ButtonAction::CentreControls; }

std::string_view name(AxisAction a) { return kAxisNames[static_cast<std::size_t>(a)]; }
std::string_view name(ButtonAction a) { return kButtonNames[static_cast<std::size_t>(a)]; }
std::optional<AxisAction> axis_action_from_name(std::string_view s) { return find<AxisAction>(kAxisNames, s); }
std::optional<ButtonAction> button_action_from_name(std::string_view s) {
  return find<ButtonAction>(kButtonNames, s);
}

}  // namespace flightsim::input
