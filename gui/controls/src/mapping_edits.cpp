#include "flightsim/controls/mapping_edits.h"

#include <algorithm>
#include <array>
#include <string_view>
#include <utility>

namespace flightsim::controls {
namespace {

using input::HatDirection;
using Kind = CapturedInput::Kind;

constexpr std::array<std::string_view, input::kAxisActionCount> kAxisLabels = {
    "Pitch (elevator)", "Roll (ailerons)", "Yaw (rudder)", "Throttle", "Mixture", "Collective",
    "Left toe brake", "Right toe brake"};

constexpr std::array<std::string_view, input::kButtonActionCount> kButtonLabels = {
    "Nose down", "Nose up", "Roll left", "Roll right", "Yaw left", "Yaw right", "Centre the controls",
    "Throttle up", "Throttle down", "Mixture richer", "Mixture leaner", "Collective up", "Collective down",
    "Brakes", "Left brake", "Right brake", "Parking brake",
    "Flaps up", "Flaps down", "Trim nose up", "Trim nose down",
    "Next view", "Pause", "Reset", "Record start / stop", "Time faster", "Time slower",
    "Look left", "Look right", "Look up", "Look down"};

bool same_input(const input::ButtonBinding& b, const CapturedInput& in) {
  return in.kind == Kind::Button && b.button == in.index;
}
bool same_input(const input::HatBinding& h, const CapturedInput& in) {
  return in.kind == Kind::Hat && h.hat == in.index && h.direction == in.direction;
}

}  // namespace

std::string action_label(AxisAction a) { return std::string(kAxisLabels[static_cast<std::size_t>(a)]); }
std::string action_label(ButtonAction a) { return std::string(kButtonLabels[static_cast<std::size_t>(a)]); }

std::string input_label(DeviceKind kind, const CapturedInput& in) {
  const std::string n = std::to_string(in.index);
  if (kind == DeviceKind::Controller) {
    if (in.kind == Kind::Axis) return std::string(input::controller_axis_name(in.index));
    if (in.kind == Kind::Button) return std::string(input::controller_button_name(in.index));
  }
  switch (in.kind) {
    case Kind::Axis: return "axis " + n;
    case Kind::Button: return "button " + n;
    case Kind::Hat: return "hat " + n + " " + std::string(input::name(in.direction));
  }
  return n;
}

const input::AxisBinding* find_axis(const DeviceMapping& m, AxisAction a) {
  const auto it = std::find_if(m.axes.begin(), m.axes.end(), [a](const auto& b) { return b.action == a; });
  return it == m.axes.end() ? nullptr : &*it;
}

input::AxisBinding* find_axis(DeviceMapping& m, AxisAction a) {
  return const_cast<input::AxisBinding*>(find_axis(std::as_const(m), a));
}

std::vector<CapturedInput> button_inputs(const DeviceMapping& m, ButtonAction a) {
  std::vector<CapturedInput> out;
  for (const auto& b : m.buttons)
    if (b.action == a) out.push_back({Kind::Button, b.button});
  for (const auto& h : m.hats)
    if (h.action == a) out.push_back({Kind::Hat, h.hat, h.direction});
  return out;
}

bool is_pressed(const DeviceState& s, const CapturedInput& in) {
  const auto i = static_cast<std::size_t>(in.index);
  if (in.kind == Kind::Button) return i < s.buttons.size() && s.buttons[i];
  if (in.kind == Kind::Hat) return i < s.hats.size() && (s.hats[i] & unsigned(in.direction));
  return false;
}

void assign_axis(DeviceMapping& m, AxisAction a, int axis) {
  input::AxisBinding b{axis, a, {}, {}};
  if (const auto* old = find_axis(m, a)) b.curve = old->curve;
  const auto same_axis = std::find_if(m.axes.begin(), m.axes.end(), [axis](const auto& x) { return x.axis == axis; });
  if (same_axis != m.axes.end()) b.calibration = same_axis->calibration;
  std::erase_if(m.axes, [&](const auto& x) { return x.action == a || x.axis == axis; });
  m.axes.push_back(b);
}

void assign_button(DeviceMapping& m, ButtonAction a, const CapturedInput& in) {
  if (in.kind == Kind::Axis) return;
  clear(m, a);
  std::erase_if(m.buttons, [&](const auto& b) { return same_input(b, in); });
  std::erase_if(m.hats, [&](const auto& h) { return same_input(h, in); });
  if (in.kind == Kind::Button)
    m.buttons.push_back({in.index, a});
  else
    m.hats.push_back({in.index, in.direction, a});
}

void clear(DeviceMapping& m, AxisAction a) {
  std::erase_if(m.axes, [a](const auto& b) { return b.action == a; });
}

void clear(DeviceMapping& m, ButtonAction a) {
  std::erase_if(m.buttons, [a](const auto& b) { return b.action == a; });
  std::erase_if(m.hats, [a](const auto& h) { return h.action == a; });
}

}  // namespace flightsim::controls
