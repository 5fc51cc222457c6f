// The SDL device layer and the engine with SDL virtual joysticks: axes through mappings (default
// and custom), calibration, buttons and hats, a game controller, hot-plug of two devices, unplug
// in flight and re-plug. Expected values are the formulas of axis_curve.h on the integers set
// on the virtual axes (1e-12, a few double operations). A real joystick plugged into the machine
// running the tests would be seen too; the tests look only at their own devices by instance id.
#include <gtest/gtest.h>

#include <algorithm>

#include "flightsim/input/input_engine.h"
#include "virtual_device.h"

namespace {

using namespace flightsim::input;
using flightsim::test::SdlJoysticks;
using flightsim::test::VirtualDevice;
constexpr double kTol = 1e-12;
constexpr double kDt = 0.005;

const DeviceView* view(const std::vector<DeviceView>& v, DeviceId id) {
  auto it = std::find_if(v.begin(), v.end(), [id](const DeviceView& d) { return d.id == id; });
  return it == v.end() ? nullptr : &*it;
}

class SdlInput : public ::testing::Test {
 protected:
  void cycle(int steps = 1) {
    engine.poll();
    for (int i = 0; i < steps; ++i) engine.step(kDt);
  }
  const fdm::Controls& c() const { return engine.controls(); }
  SdlJoysticks sdl;
  InputEngine engine;
};

TEST_F(SdlInput, ControllerNamesMatchSdl) {
  for (int i = 0; i < kControllerAxisCount; ++i)
    EXPECT_EQ(controller_axis_name(i), SDL_GameControllerGetStringForAxis(SDL_GameControllerAxis(i)));
  for (int i = 0; i < kControllerButtonCount; ++i)
    EXPECT_EQ(controller_button_name(i), SDL_GameControllerGetStringForButton(SDL_GameControllerButton(i)));
}

TEST_F(SdlInput, AFlightStickIsFoundWithItsGuidAndGetsTheStickDefaults) {
  VirtualDevice stick(SDL_JOYSTICK_TYPE_FLIGHT_STICK, 4, 8, 1, "Test Stick");
  const auto changes = engine.poll();
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].kind, DeviceChange::Kind::Added);
  EXPECT_EQ(changes[0].id, stick.id());
  const auto devices = engine.devices();
  const DeviceView* d = view(devices, stick.id());
  ASSERT_NE(d, nullptr);
  std::string guid = stick.guid();
  std::transform(guid.begin(), guid.end(), guid.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
  EXPECT_EQ(d->info.guid, guid);
  EXPECT_EQ(d->info.name, "Test Stick");
  EXPECT_EQ(d->info.kind, DeviceKind::Joystick);
  EXPECT_EQ(d->info.type, JoystickType::FlightStick);
  EXPECT_EQ(d->info.axes, 4);
  EXPECT_FALSE(d->saved);
  EXPECT_EQ(d->mapping, default_mapping(d->info));

  stick.axis(0, 24000);   // roll, dead zone 0.05 and expo 0.3 by default
  stick.axis(3, -32768);  // throttle lever fully forward (axis 2 is the twist)
  cycle();
  const double x = (24000.0 / 32767.0 - 0.05) / 0.95;
  EXPECT_NEAR(c().roll, 0.7 * x + 0.3 * x * x * x, kTol);
  EXPECT_NEAR(c().throttle, 1.0, kTol);
}

TEST_F(SdlInput, AxisToActionWithInversionDeadZoneCurveAndCalibration) {
  VirtualDevice stick(SDL_JOYSTICK_TYPE_FLIGHT_STICK, 3, 2, 0, "Test Stick");
  engine.poll();
  DeviceMapping m = view(engine.devices(), stick.id())->mapping;
  m.axes = {{1, AxisAction::Pitch, {-20000, 1000, 30000}, {true, 0.2, 0.4}}};
  engine.set_mapping(m);
  stick.axis(1, 15500);  // 0.5 on this calibration
  cycle();
  EXPECT_NEAR(c().pitch, -0.24609375, kTol);  // see AxisCurve.TheStagesComposeInOrder
  stick.axis(1, 1000);
  cycle();
  EXPECT_EQ(c().pitch, 0.0);
  stick.axis(1, -32768);
  cycle();
  EXPECT_NEAR(c().pitch, 1.0, kTol);  // inverted full forward
  EXPECT_TRUE(view(engine.devices(), stick.id())->saved);
}

TEST_F(SdlInput, ButtonsAndHatsDriveActions) {
  VirtualDevice stick(SDL_JOYSTICK_TYPE_FLIGHT_STICK, 4, 8, 1, "Test Stick");
  engine.poll();
  stick.button(0, true);  // brakes
  stick.hat(0, SDL_HAT_DOWN);  // trim nose up
  cycle(100);  // 0.5 s
  EXPECT_EQ(c().brake_left, 1.0);
  EXPECT_NEAR(c().pitch_trim, 0.1, kTol);
  stick.button(0, false);
  stick.hat(0, SDL_HAT_RIGHT);  // flaps down
  cycle();
  stick.hat(0, SDL_HAT_CENTERED);
  cycle();
  stick.hat(0, SDL_HAT_RIGHT);
  cycle();
  stick.button(1, true);  // view
  cycle();
  EXPECT_EQ(c().brake_left, 0.0);
  EXPECT_NEAR(c().flaps, 2.0 / 3.0, kTol);
  const auto events = engine.mixer().take_events();
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].action, ButtonAction::FlapsDown);
  EXPECT_EQ(events[2].action, ButtonAction::ViewNext);
}

TEST_F(SdlInput, AGameControllerUsesSdlsLayout) {
  VirtualDevice pad(SDL_JOYSTICK_TYPE_GAMECONTROLLER, 6, 15, 0, "Test Pad");
  engine.poll();
  const auto devices = engine.devices();
  const DeviceView* d = view(devices, pad.id());
  ASSERT_NE(d, nullptr);
  ASSERT_EQ(d->info.kind, DeviceKind::Controller);
  pad.axis(1, 32767);   // left stick pulled back
  pad.axis(5, 32767);   // right trigger fully in
  pad.button(3, true);  // y: throttle up
  cycle(200);           // 1 s
  EXPECT_NEAR(c().pitch, 1.0, kTol);
  EXPECT_NEAR(c().brake_right, 1.0, kTol);
  EXPECT_NEAR(c().brake_left, 0.0, kTol);  // trigger at rest
  EXPECT_NEAR(c().throttle, 0.5, kTol);
  pad.button(3, false);
  pad.button(6, true);  // start: pause
  cycle();
  const auto events = engine.mixer().take_events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].action, ButtonAction::Pause);
}

TEST_F(SdlInput, HotPlugOfTwoDevicesAndUnplugInFlight) {
  auto stick = std::make_unique<VirtualDevice>(SDL_JOYSTICK_TYPE_FLIGHT_STICK, 2, 2, 0, "Test Stick");
  VirtualDevice quadrant(SDL_JOYSTICK_TYPE_THROTTLE, 3, 2, 0, "Test Quadrant", 0x5678);
  EXPECT_EQ(engine.poll().size(), 2u);
  stick->axis(1, 16384);
  quadrant.axis(0, -32768);  // throttle lever forward
  cycle();
  const double pitch = (16384.0 / 32767.0 - 0.05) / 0.95;
  const double expected_pitch = 0.7 * pitch + 0.3 * pitch * pitch * pitch;
  EXPECT_NEAR(c().pitch, expected_pitch, kTol);
  EXPECT_NEAR(c().throttle, 1.0, kTol);
  const std::string guid = view(engine.devices(), stick->id())->info.guid;

  stick->unplug();  // in flight
  const auto changes = engine.poll();
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].kind, DeviceChange::Kind::Removed);
  quadrant.axis(0, 0);  // the other device goes on working (its index shifted from 1 to 0)
  cycle(50);
  EXPECT_NEAR(c().pitch, expected_pitch, kTol);  // held
  EXPECT_NEAR(c().throttle, 1.0 - 32768.0 / 65535.0, kTol);
  EXPECT_NE(engine.mixer().warning().find("Test Stick"), std::string::npos);

  stick = std::make_unique<VirtualDevice>(SDL_JOYSTICK_TYPE_FLIGHT_STICK, 2, 2, 0, "Test Stick");  // plugged back
  stick->axis(1, -32768);
  cycle();
  const auto devices = engine.devices();
  const DeviceView* d = view(devices, stick->id());
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->info.guid, guid);
  EXPECT_NEAR(c().pitch, -1.0, kTol);  // resumed
  EXPECT_TRUE(engine.mixer().warning().empty());
}

TEST_F(SdlInput, ResetMappingGoesBackToTheDefaults) {
  VirtualDevice stick(SDL_JOYSTICK_TYPE_FLIGHT_STICK, 2, 2, 0, "Test Stick");
  engine.poll();
  DeviceMapping m = view(engine.devices(), stick.id())->mapping;
  const DeviceMapping defaults = m;
  m.axes.clear();
  engine.set_mapping(m);
  EXPECT_TRUE(view(engine.devices(), stick.id())->mapping.axes.empty());
  engine.reset_mapping(m.guid);
  EXPECT_EQ(view(engine.devices(), stick.id())->mapping, defaults);
  EXPECT_EQ(engine.mappings().find(m.guid), nullptr);
}

}  // namespace
