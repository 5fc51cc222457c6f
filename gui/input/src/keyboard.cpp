#include "flightsim/input/keyboard.h"

#include <string>

namespace flightsim::input {
namespace {

using B = ButtonAction;

constexpr std::array<std::string_view, 24> kSpecialNames = {
    "up", "down", "left", "right", "page_up", "page_down", "home", "end", "escape", "comma", "period",
    "left_bracket", "right_bracket", "kp0", "kp1", "kp2", "kp3", "kp4", "kp5", "kp6", "kp7", "kp8", "kp9",
    "kp_enter"};
constexpr int kFirstLetter = static_cast<int>(Key::A);
static_assert(kSpecialNames.size() == kFirstLetter);

constexpr std::string_view kLetters = "abcdefghijklmnopqrstuvwxyz";

// Keys that mean the same whatever the modifiers.
std::optional<ButtonAction> plain(Key k, LeverKeys levers) {
  const bool heli = levers == LeverKeys::Collective;
  switch (k) {
    case Key::Up: case Key::Kp8: return B::PitchDown;
    case Key::Down: case Key::Kp2: return B::PitchUp;
    case Key::Left: case Key::Kp4: return B::RollLeft;
    case Key::Right: case Key::Kp6: return B::RollRight;
    case Key::Kp0: return B::YawLeft;
    case Key::KpEnter: return B::YawRight;
    case Key::Kp5: return B::CentreControls;
    case Key::PageUp: case Key::Kp9: return heli ? B::CollectiveUp : B::ThrottleUp;
    case Key::PageDown: case Key::Kp3: return heli ? B::CollectiveDown : B::ThrottleDown;
    case Key::Home: case Key::Kp7: return B::TrimDown;
    case Key::End: case Key::Kp1: return B::TrimUp;
    case Key::Comma: return B::BrakeLeft;
    case Key::Period: return B::BrakeRight;
    case Key::RightBracket: return B::FlapsDown;
    case Key::LeftBracket: return B::FlapsUp;
    case Key::P: return B::Pause;
    case Key::V: return B::ViewNext;
    default: return std::nullopt;
  }
}

// Letters whose meaning changes with shift.
std::optional<ButtonAction> shifted(Key k, bool shift) {
  switch (k) {
    case Key::B: return shift ? B::ParkingBrake : B::Brakes;
    case Key::F: return shift ? B::FlapsUp : B::FlapsDown;
    case Key::M: return shift ? B::MixtureRicher : B::MixtureLeaner;
    case Key::A: return shift ? B::TimeSlower : B::TimeFaster;
    case Key::Escape: return shift ? std::optional(B::Reset) : std::nullopt;
    // Shift with the arrows turns the head in the cockpit view (the stick keys stay unshifted).
    case Key::Left: return shift ? std::optional(B::LookLeft) : std::nullopt;
    case Key::Right: return shift ? std::optional(B::LookRight) : std::nullopt;
    case Key::Up: return shift ? std::optional(B::LookUp) : std::nullopt;
    case Key::Down: return shift ? std::optional(B::LookDown) : std::nullopt;
    default: return std::nullopt;
  }
}

}  // namespace

std::string_view name(Key k) {
  const int i = static_cast<int>(k);
  return i < kFirstLetter ? kSpecialNames[static_cast<std::size_t>(i)]
                          : kLetters.substr(static_cast<std::size_t>(i - kFirstLetter), 1);
}

std::optional<Key> key_from_name(std::string_view s) {
  for (int i = 0; i < kKeyCount; ++i)
    if (name(static_cast<Key>(i)) == s) return static_cast<Key>(i);
  return std::nullopt;
}

std::optional<ButtonAction> Keyboard::binding(Key k, Modifiers m) const {
  if (m.ctrl) return k == Key::R ? std::optional(B::Record) : std::nullopt;
  if (auto a = shifted(k, m.shift)) return a;
  return plain(k, levers_);
}

std::optional<ButtonAction> Keyboard::key_down(Key k, Modifiers m) {
  auto& slot = down_[static_cast<std::size_t>(k)];
  if (slot != kNone) return std::nullopt;  // auto-repeat: one press until the key comes up
  const auto a = binding(k, m);
  if (!a) return std::nullopt;
  slot = static_cast<std::uint8_t>(*a);
  return a;
}

void Keyboard::key_up(Key k) { down_[static_cast<std::size_t>(k)] = kNone; }

bool Keyboard::held(ButtonAction a) const {
  if (!is_held(a)) return false;
  for (std::uint8_t d : down_)
    if (d == static_cast<std::uint8_t>(a)) return true;
  return false;
}

}  // namespace flightsim::input
