#include "flightsim/input/control_mixer.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace flightsim::input {
namespace {

bool binds(const DeviceMapping& m, AxisAction a) {
  return std::any_of(m.axes.begin(), m.axes.end(), [a](const AxisBinding& b) { return b.action == a; });
}

template <class T>
T at_or(const std::vector<T>& v, int i, T fallback) {
  return i >= 0 && static_cast<std::size_t>(i) < v.size() ? v[static_cast<std::size_t>(i)] : fallback;
}

// Axis actions whose value sits in fdm::Controls as one field each.
double& field(fdm::Controls& c, AxisAction a) {
  switch (a) {
    case AxisAction::Pitch: return c.pitch;
    case AxisAction::Roll: return c.roll;
    case AxisAction::Yaw: return c.yaw;
    case AxisAction::Throttle: return c.throttle;
    case AxisAction::Mixture: return c.mixture;
    case AxisAction::Collective: return c.collective;
    case AxisAction::BrakeLeft: return c.brake_left;
    case AxisAction::BrakeRight: return c.brake_right;
  }
  return c.pitch;
}

}  // namespace

ControlMixer::Device* ControlMixer::find(DeviceId id) {
  auto it = std::find_if(devices_.begin(), devices_.end(), [id](const Device& d) { return d.id == id; });
  return it == devices_.end() ? nullptr : &*it;
}
const ControlMixer::Device* ControlMixer::find(DeviceId id) const { return const_cast<ControlMixer*>(this)->find(id); }

const DeviceMapping* ControlMixer::mapping(DeviceId id) const {
  const Device* d = find(id);
  return d ? &d->mapping : nullptr;
}

void ControlMixer::connect(DeviceId id, DeviceMapping mapping) {
  if (find(id)) return;
  devices_.push_back({id, std::move(mapping), {}, {}, {}});
  reassign();
}

void ControlMixer::disconnect(DeviceId id) {
  for (AxisOwner& o : owners_)
    if (o.device == id) o.device = -1;  // held at o.value
  std::erase_if(devices_, [id](const Device& d) { return d.id == id; });
  reassign();
}

void ControlMixer::remap(const DeviceMapping& mapping) {
  for (Device& d : devices_)
    if (d.mapping.guid == mapping.guid) {
      d.mapping = mapping;
      d.button_on.clear();
      d.hat_on.clear();
    }
  reassign();
}

void ControlMixer::forget(const std::string& guid) {
  fdm::Controls start = digital_.values();
  for (int i = 0; i < kAxisActionCount; ++i) {
    AxisOwner& o = owners_[static_cast<std::size_t>(i)];
    if (o.held() && o.guid == guid) {
      field(start, static_cast<AxisAction>(i)) = o.value;  // the keys carry on from here
      o = {};
    }
  }
  digital_.set_values(start);
  reassign();
}

void ControlMixer::set_values(const fdm::Controls& c) {
  fdm::Controls now = digital_.values();  // a copy: field() gives write access
  fdm::Controls v = c;
  v.roll = now.roll;
  v.yaw = now.yaw;
  // A start value that is not a number (a failed trim's) would fly on as one and fault the FDM:
  // such a control stays where it is.
  for (int i = 0; i < kAxisActionCount; ++i) {
    const auto a = static_cast<AxisAction>(i);
    if (!std::isfinite(field(v, a))) field(v, a) = field(now, a);
  }
  if (!std::isfinite(v.flaps)) v.flaps = now.flaps;
  if (!std::isfinite(v.pitch_trim)) v.pitch_trim = now.pitch_trim;
  digital_.set_values(v);
}

void ControlMixer::reassign() {
  for (int i = 0; i < kAxisActionCount; ++i) {
    const auto a = static_cast<AxisAction>(i);
    AxisOwner& o = owners_[static_cast<std::size_t>(i)];
    if (o.device >= 0) {
      const Device* d = find(o.device);
      if (d && binds(d->mapping, a)) continue;  // still owned
      o = {};                                   // remapped away
    }
    for (const Device& d : devices_) {
      if (!binds(d.mapping, a) || (o.held() && d.mapping.guid != o.guid)) continue;
      o = {d.mapping.guid, d.mapping.name, d.id, o.value};  // taken, or resumed by the same model
      break;
    }
  }
}

void ControlMixer::update(DeviceId id, const DeviceState& state) {
  if (Device* d = find(id)) d->state = state;
}

std::optional<double> ControlMixer::axis_value(const Device& d, AxisAction a) const {
  std::optional<double> best;
  for (const AxisBinding& b : d.mapping.axes) {
    if (b.action != a || static_cast<std::size_t>(b.axis) >= d.state.axes.size()) continue;
    const double v = evaluate(b.calibration, b.curve, d.state.axes[static_cast<std::size_t>(b.axis)], is_bipolar(a));
    if (!best || std::abs(v) > std::abs(*best)) best = v;  // two axes on one action: the one deflected more
  }
  return best;
}

void ControlMixer::press(ButtonAction a) {
  const double v = digital_.press(a);
  if (is_event(a)) events_.push_back({a, v});
}

void ControlMixer::key_down(Key k, Modifiers m) {
  if (const auto a = keyboard_.key_down(k, m); a && !is_held(*a)) press(*a);
}

void ControlMixer::scan_buttons(Device& d, std::array<bool, kButtonActionCount>& held) {
  const DeviceMapping& m = d.mapping;
  d.button_on.resize(m.buttons.size(), false);
  d.hat_on.resize(m.hats.size(), false);
  auto handle = [&](ButtonAction a, bool on, std::vector<bool>::reference was) {
    if (is_held(a)) held[static_cast<std::size_t>(a)] = held[static_cast<std::size_t>(a)] || on;
    else if (on && !was) press(a);
    was = on;
  };
  for (std::size_t i = 0; i < m.buttons.size(); ++i)
    handle(m.buttons[i].action, at_or<std::uint8_t>(d.state.buttons, m.buttons[i].button, 0) != 0, d.button_on[i]);
  for (std::size_t i = 0; i < m.hats.size(); ++i) {
    const unsigned hat = at_or<std::uint8_t>(d.state.hats, m.hats[i].hat, 0);
    handle(m.hats[i].action, (hat & static_cast<unsigned>(m.hats[i].direction)) != 0, d.hat_on[i]);
  }
}

void ControlMixer::step(double dt) {
  std::array<bool, kButtonActionCount> held{};
  for (Device& d : devices_) scan_buttons(d, held);
  for (int i = 0; i < kButtonActionCount; ++i) {
    const auto a = static_cast<ButtonAction>(i);
    if (is_held(a)) digital_.set_held(a, held[static_cast<std::size_t>(i)] || keyboard_.held(a));
  }
  digital_.advance(dt);

  controls_ = digital_.values();
  for (int i = 0; i < kAxisActionCount; ++i) {
    const auto a = static_cast<AxisAction>(i);
    AxisOwner& o = owners_[static_cast<std::size_t>(i)];
    if (o.guid.empty()) continue;
    if (const Device* d = o.held() ? nullptr : find(o.device))
      if (auto v = axis_value(*d, a)) o.value = *v;
    double& f = field(controls_, a);
    const bool brake = a == AxisAction::BrakeLeft || a == AxisAction::BrakeRight;
    f = brake ? std::max(f, o.value) : o.value;
  }
}

HeadPan ControlMixer::head_pan() const {
  auto on = [this](ButtonAction a) { return digital_.held(a) ? 1 : 0; };
  return {on(ButtonAction::LookRight) - on(ButtonAction::LookLeft), on(ButtonAction::LookUp) - on(ButtonAction::LookDown)};
}

std::vector<ActionEvent> ControlMixer::take_events() {
  std::vector<ActionEvent> out;
  out.swap(events_);
  return out;
}

bool ControlMixer::holding() const {
  return std::any_of(owners_.begin(), owners_.end(), [](const AxisOwner& o) { return o.held(); });
}

std::string ControlMixer::warning() const {
  std::ostringstream out;
  std::vector<std::string> guids;
  for (const AxisOwner& o : owners_) {
    if (!o.held() || std::find(guids.begin(), guids.end(), o.guid) != guids.end()) continue;
    guids.push_back(o.guid);
    if (out.tellp() > 0) out << "; ";
    out << "device \"" << o.name << "\" unplugged: ";
    bool first = true;
    for (int i = 0; i < kAxisActionCount; ++i)
      if (const AxisOwner& p = owners_[static_cast<std::size_t>(i)]; p.held() && p.guid == o.guid) {
        out << (first ? "" : ", ") << name(static_cast<AxisAction>(i));
        first = false;
      }
    out << " held at their last values until it is plugged back in";
  }
  return out.str();
}

}  // namespace flightsim::input
