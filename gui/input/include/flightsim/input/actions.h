#pragma once
// What a control can do. Axis actions take a continuous value from a device axis; button actions
// are driven by buttons, hat directions and keys. Held actions (brakes, trim, the keyboard's
// stick keys) act while pressed; the others act once per press, and those the GUI must see
// (pause, view, record, ...) are also queued as ActionEvents.
#include <cstdint>
#include <optional>
#include <string_view>

namespace flightsim::input {

enum class AxisAction : std::uint8_t {
  Pitch,       // -1 stick forward .. +1 stick back
  Roll,        // -1 left .. +1 right
  Yaw,         // -1 left pedal .. +1 right pedal
  Throttle,    // 0 .. 1
  Mixture,     // 0 cut-off .. 1 full rich
  Collective,  // 0 down .. 1 up
  BrakeLeft,   // 0 .. 1 (toe brake)
  BrakeRight,  // 0 .. 1 (toe brake)
};
inline constexpr int kAxisActionCount = 8;

enum class ButtonAction : std::uint8_t {
  PitchDown, PitchUp, RollLeft, RollRight, YawLeft, YawRight, CentreControls,
  ThrottleUp, ThrottleDown, MixtureRicher, MixtureLeaner, CollectiveUp, CollectiveDown,
  Brakes, BrakeLeft, BrakeRight, ParkingBrake,
  FlapsUp, FlapsDown, TrimUp, TrimDown,
  ViewNext, Pause, Reset, Record, TimeFaster, TimeSlower,
  LookLeft, LookRight, LookUp, LookDown,  // turn the cockpit view's head while held (a hat's usual job)
};
inline constexpr int kButtonActionCount = 31;

/// Pitch, roll and yaw are centred (-1..1); the others run from 0 to 1.
bool is_bipolar(AxisAction a);
/// True for actions that act as long as they are pressed (as opposed to once per press).
bool is_held(ButtonAction a);
/// True for actions the GUI must be told about (queued as events): view, pause, reset, record,
/// time acceleration, and the flaps and parking-brake changes it shows.
bool is_event(ButtonAction a);

/// Names used in the mapping file and the CLI, e.g. "pitch", "flaps_down".
std::string_view name(AxisAction a);
std::string_view name(ButtonAction a);
std::optional<AxisAction> axis_action_from_name(std::string_view s);
std::optional<ButtonAction> button_action_from_name(std::string_view s);

/// One press of an event action, for the GUI. `value` is the state after it where there is one
/// (flap setting 0..1, parking brake 0/1), otherwise 0.
struct ActionEvent {
  ButtonAction action = ButtonAction::Pause;
  double value = 0.0;
};

}  // namespace flightsim::input
