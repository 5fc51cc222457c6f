#include "flightsim/input/default_mappings.h"

namespace flightsim::input {
namespace {

using A = AxisAction;
using B = ButtonAction;

constexpr double kStickDeadZone = 0.05;     // worn or cheap sticks rest a few percent off centre
constexpr double kControllerDeadZone = 0.1;  // thumb sticks rest further off
constexpr double kStickExpo = 0.3;

AxisBinding axis(int index, A action, double dead_zone, double expo, bool invert = false) {
  AxisBinding b;
  b.axis = index;
  b.action = action;
  b.curve = {invert, dead_zone, expo};
  return b;
}

DeviceMapping controller_defaults() {
  DeviceMapping m;
  m.kind = DeviceKind::Controller;
  m.axes = {axis(0, A::Roll, kControllerDeadZone, kStickExpo), axis(1, A::Pitch, kControllerDeadZone, kStickExpo),
            axis(2, A::Yaw, kControllerDeadZone, kStickExpo), axis(4, A::BrakeLeft, kControllerDeadZone, 0.0),
            axis(5, A::BrakeRight, kControllerDeadZone, 0.0)};
  // Through SDL's controller API a trigger reads 0 at rest and 32767 pressed.
  for (AxisBinding& b : m.axes)
    if (b.axis >= 4) b.calibration.raw_min = 0;
  m.buttons = {{0, B::ThrottleDown}, {3, B::ThrottleUp},     {1, B::Brakes},    {2, B::ParkingBrake},
               {9, B::FlapsUp},      {10, B::FlapsDown},     {11, B::TrimDown}, {12, B::TrimUp},
               {13, B::ViewNext},    {14, B::ViewNext},      {6, B::Pause},     {4, B::Reset}};
  return m;
}

DeviceMapping stick_defaults(const DeviceInfo& d) {
  DeviceMapping m;
  if (d.axes > 0) m.axes.push_back(axis(0, A::Roll, kStickDeadZone, kStickExpo));
  if (d.axes > 1) m.axes.push_back(axis(1, A::Pitch, kStickDeadZone, kStickExpo));
  // Sticks with a twist report it before the throttle (Linux: ABS_RZ before ABS_THROTTLE); a
  // three-axis stick has a throttle and no twist.
  if (d.axes == 3) m.axes.push_back(axis(2, A::Throttle, 0.0, 0.0, /*invert=*/true));
  if (d.axes > 3) {
    m.axes.push_back(axis(2, A::Yaw, kStickDeadZone, kStickExpo));
    m.axes.push_back(axis(3, A::Throttle, 0.0, 0.0, /*invert=*/true));
  }
  if (d.buttons > 0) m.buttons.push_back({0, B::Brakes});
  if (d.buttons > 1) m.buttons.push_back({1, B::ViewNext});
  if (d.hats > 0)
    m.hats = {{0, HatDirection::Up, B::TrimDown}, {0, HatDirection::Down, B::TrimUp},
              {0, HatDirection::Left, B::FlapsUp}, {0, HatDirection::Right, B::FlapsDown}};
  if (d.hats > 1)  // a second hat looks around the cockpit
    m.hats.insert(m.hats.end(), {{1, HatDirection::Up, B::LookUp}, {1, HatDirection::Down, B::LookDown},
                                 {1, HatDirection::Left, B::LookLeft}, {1, HatDirection::Right, B::LookRight}});
  return m;
}

DeviceMapping throttle_defaults(const DeviceInfo& d) {
  DeviceMapping m;
  const A levers[] = {A::Throttle, A::Mixture, A::Collective};
  for (int i = 0; i < d.axes && i < 3; ++i) m.axes.push_back(axis(i, levers[i], 0.0, 0.0, /*invert=*/true));
  if (d.buttons > 0) m.buttons.push_back({0, B::FlapsUp});
  if (d.buttons > 1) m.buttons.push_back({1, B::FlapsDown});
  return m;
}

}  // namespace

DeviceMapping default_mapping(const DeviceInfo& device) {
  DeviceMapping m = device.kind == DeviceKind::Controller ? controller_defaults()
                    : device.type == JoystickType::Throttle ? throttle_defaults(device)
                                                              : stick_defaults(device);
  m.guid = device.guid;
  m.name = device.name;
  return m;
}

}  // namespace flightsim::input
