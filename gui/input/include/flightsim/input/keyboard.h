#pragma once
// Keyboard flying, independent of any GUI toolkit: the GUI turns its key events into Key values
// (or key names) and modifiers and feeds them here. Keys follow FlightGear (and mostly X-Plane):
//   Up / kp8 nose down (stick forward)     Down / kp2 nose up (stick back)
//   Left / kp4, Right / kp6 ailerons       kp0 / kp_enter rudder left / right
//   kp5 centre stick and rudder            PageUp / kp9, PageDown / kp3 throttle (or collective)
//   Home / kp7 trim nose down              End / kp1 trim nose up
//   b brakes (held)   , left brake   . right brake   shift-b parking brake
//   f or ] flaps down a notch          shift-f or [ flaps up a notch
//   m mixture leaner   shift-m richer  p pause   v next view   a / shift-a time faster / slower
//   ctrl-r record start/stop            shift-Escape reset
// What the keys move and how fast is DigitalControls.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "flightsim/input/actions.h"

namespace flightsim::input {

enum class Key : std::uint8_t {
  Up, Down, Left, Right, PageUp, PageDown, Home, End, Escape, Comma, Period, LeftBracket, RightBracket,
  Kp0, Kp1, Kp2, Kp3, Kp4, Kp5, Kp6, Kp7, Kp8, Kp9, KpEnter,
  A, B, C, D, E, F, G, H, I, J, K, L, M, N, O, P, Q, R, S, T, U, V, W, X, Y, Z,
};
inline constexpr int kKeyCount = static_cast<int>(Key::Z) + 1;

struct Modifiers {
  bool shift = false;
  bool ctrl = false;
};

/// "up", "kp8", "kp_enter", "page_up", "comma", "a", ... (letters in lower case).
std::string_view name(Key k);
std::optional<Key> key_from_name(std::string_view s);

/// For a helicopter the throttle keys move the collective.
enum class LeverKeys { Throttle, Collective };

class Keyboard {
 public:
  explicit Keyboard(LeverKeys levers = LeverKeys::Throttle) : levers_(levers) {}

  /// The action bound to a key with these modifiers, if any.
  std::optional<ButtonAction> binding(Key k, Modifiers m) const;

  /// A key went down: returns the action it starts (the caller applies once-per-press actions;
  /// held ones stay held until key_up). Auto-repeat (a second key_down before key_up) does nothing.
  std::optional<ButtonAction> key_down(Key k, Modifiers m = {});
  void key_up(Key k);
  /// Window focus lost: everything is released.
  void release_all() { down_.fill(kNone); }

  /// Whether any key now holds this action.
  bool held(ButtonAction a) const;
  /// What the throttle keys move.
  LeverKeys levers() const { return levers_; }

 private:
  static constexpr std::uint8_t kNone = 0xff;
  LeverKeys levers_;
  std::array<std::uint8_t, kKeyCount> down_ = filled();  // per key: the action it holds, or kNone
  static constexpr std::array<std::uint8_t, kKeyCount> filled() {
    std::array<std::uint8_t, kKeyCount> a{};
    a.fill(kNone);
    return a;
  }
};

}  // namespace flightsim::input
