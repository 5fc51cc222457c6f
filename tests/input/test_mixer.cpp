// The mixer with hand-made device readings (no SDL): which device drives which action, holding
// on unplug, resuming on re-plug, buttons and hats, brakes, remapping. Exact values are formulas
// of axis_curve.h on integer raw readings (a few operations: 1e-12).
#include <gtest/gtest.h>

#include "flightsim/input/control_mixer.h"
#include "flightsim/input/default_mappings.h"

namespace {

using namespace flightsim::input;
constexpr double kTol = 1e-12;
constexpr double kDt = 0.01;
const std::string kStickGuid(32, 'a');
const std::string kOtherStickGuid(32, 'b');
const std::string kThrottleGuid(32, 'c');

DeviceMapping linear_stick(const std::string& guid) {
  DeviceMapping m = default_mapping({guid, "stick " + guid.substr(0, 1), DeviceKind::Joystick,
                                     JoystickType::FlightStick, 4, 8, 1});
  for (AxisBinding& b : m.axes) b.curve.dead_zone = b.curve.expo = 0.0;  // linear; the throttle stays inverted
  return m;
}

DeviceMapping quadrant() {
  return default_mapping({kThrottleGuid, "quadrant", DeviceKind::Joystick, JoystickType::Throttle, 3, 2, 0});
}

DeviceState stick_state(int roll, int pitch, int throttle = 32767, int yaw = 0) {
  DeviceState s;
  s.axes = {roll, pitch, yaw, throttle};  // a twist stick: axis 2 twist, 3 throttle
  s.buttons.assign(8, 0);
  s.hats.assign(1, 0);
  return s;
}

TEST(Mixer, StickAxesDriveTheirActions) {
  ControlMixer m;
  m.connect(7, linear_stick(kStickGuid));
  m.update(7, stick_state(-16384, 16384, -32768, 8000));
  m.step(kDt);
  EXPECT_NEAR(m.controls().roll, -0.5, kTol);
  EXPECT_NEAR(m.controls().pitch, 16384.0 / 32767.0, kTol);
  EXPECT_NEAR(m.controls().throttle, 1.0, kTol);  // inverted lever, pushed fully forward (raw min)
  EXPECT_NEAR(m.controls().yaw, 8000.0 / 32767.0, kTol);
  EXPECT_EQ(m.owner(AxisAction::Pitch).device, 7);
  EXPECT_EQ(m.owner(AxisAction::Mixture).guid, "");  // unbound: the keys drive it
}

TEST(Mixer, TheMappingCurveIsApplied) {
  DeviceMapping map = linear_stick(kStickGuid);
  map.axes[1].curve = {true, 0.1, 0.5};
  ControlMixer m;
  m.connect(1, map);
  m.update(1, stick_state(0, 22000));
  m.step(kDt);
  const double x = -(22000.0 / 32767.0 - 0.1) / 0.9;  // inverted, then dead zone
  EXPECT_NEAR(m.controls().pitch, 0.5 * x + 0.5 * x * x * x, kTol);
}

TEST(Mixer, TwoDevicesShareTheWorkAndTheFirstOwnsWhatBothBind) {
  ControlMixer m;
  m.connect(1, linear_stick(kStickGuid));
  m.connect(2, quadrant());
  m.connect(3, linear_stick(kOtherStickGuid));
  m.update(1, stick_state(0, 10000));
  m.update(2, DeviceState{{-32768, 0, 32767}, {0, 0}, {}});
  m.update(3, stick_state(0, -30000));
  m.step(kDt);
  EXPECT_EQ(m.owner(AxisAction::Pitch).device, 1);
  EXPECT_NEAR(m.controls().pitch, 10000.0 / 32767.0, kTol);
  EXPECT_EQ(m.owner(AxisAction::Throttle).device, 1);  // the stick's lever came first
  EXPECT_EQ(m.owner(AxisAction::Mixture).device, 2);
  EXPECT_NEAR(m.controls().mixture, 1.0 - 32768.0 / 65535.0, kTol);
  EXPECT_EQ(m.owner(AxisAction::Collective).device, 2);
  EXPECT_NEAR(m.controls().collective, 0.0, kTol);
}

TEST(Mixer, UnpluggedInFlightHoldsAndReplugResumes) {
  ControlMixer m;
  m.connect(1, linear_stick(kStickGuid));
  m.connect(2, quadrant());
  m.update(1, stick_state(8192, 16384));
  m.update(2, DeviceState{{0, -32768, 0}, {0, 0}, {}});
  m.step(kDt);
  const fdm::Controls before = m.controls();
  EXPECT_TRUE(m.warning().empty());

  m.disconnect(1);
  m.key_down(Key::Up);  // the keys do not fight a held axis
  m.connect(3, linear_stick(kOtherStickGuid));  // nor does another model of stick
  m.update(3, stick_state(-32768, -32768));
  for (int i = 0; i < 100; ++i) m.step(kDt);
  EXPECT_EQ(m.controls().pitch, before.pitch);
  EXPECT_EQ(m.controls().roll, before.roll);
  EXPECT_EQ(m.controls().throttle, before.throttle);
  EXPECT_TRUE(m.owner(AxisAction::Pitch).held());
  EXPECT_EQ(m.controls().mixture, 1.0);  // the quadrant still flies its levers
  EXPECT_TRUE(m.holding());
  const std::string w = m.warning();
  EXPECT_NE(w.find("stick a"), std::string::npos) << w;
  EXPECT_NE(w.find("pitch"), std::string::npos) << w;
  EXPECT_NE(w.find("roll"), std::string::npos) << w;

  m.connect(9, linear_stick(kStickGuid));  // the same model plugged back in, with a new id
  m.update(9, stick_state(0, -16384));
  m.step(kDt);
  EXPECT_EQ(m.owner(AxisAction::Pitch).device, 9);
  EXPECT_NEAR(m.controls().pitch, -0.5, kTol);
  EXPECT_FALSE(m.holding());
  EXPECT_TRUE(m.warning().empty());
}

TEST(Mixer, ForgettingAHeldDeviceHandsItsActionsOver) {
  ControlMixer m;
  m.connect(1, linear_stick(kStickGuid));
  m.update(1, stick_state(0, 16384, 0));
  m.step(kDt);
  m.disconnect(1);
  m.forget(kStickGuid);
  m.step(kDt);
  EXPECT_FALSE(m.holding());
  EXPECT_EQ(m.owner(AxisAction::Pitch).guid, "");
  EXPECT_NEAR(m.controls().pitch, 16384.0 / 32767.0, kTol);  // the keys start where the stick was
  m.connect(2, linear_stick(kOtherStickGuid));
  m.update(2, stick_state(0, -16384));
  m.step(kDt);
  EXPECT_EQ(m.owner(AxisAction::Pitch).device, 2);
  EXPECT_NEAR(m.controls().pitch, -0.5, kTol);
}

TEST(Mixer, ButtonsAndHatsDriveHeldAndOncePerPressActions) {
  ControlMixer m;
  m.connect(1, linear_stick(kStickGuid));
  DeviceState s = stick_state(0, 0);
  s.buttons[0] = 1;                                               // trigger: brakes
  s.hats[0] = unsigned(HatDirection::Down) | unsigned(HatDirection::Right);  // diagonal: trim up + flaps down
  m.update(1, s);
  for (int i = 0; i < 50; ++i) m.step(kDt);
  EXPECT_EQ(m.controls().brake_left, 1.0);
  EXPECT_EQ(m.controls().brake_right, 1.0);
  EXPECT_NEAR(m.controls().pitch_trim, 0.1, kTol);  // 0.5 s at 0.2 per second
  EXPECT_NEAR(m.controls().flaps, 1.0 / 3.0, kTol); // one notch for one press, however long held
  s.buttons[0] = 0;
  s.hats[0] = 0;
  m.update(1, s);
  m.step(kDt);
  s.hats[0] = unsigned(HatDirection::Right);
  m.update(1, s);
  m.step(kDt);
  EXPECT_EQ(m.controls().brake_left, 0.0);
  EXPECT_NEAR(m.controls().flaps, 2.0 / 3.0, kTol);
  const auto events = m.take_events();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].action, ButtonAction::FlapsDown);
}

TEST(Mixer, ASecondHatLooksAroundAndOppositeDirectionsCancel) {
  // A stick with two hats: the default mapping gives the second one the look actions.
  ControlMixer m;
  m.connect(1, default_mapping({kStickGuid, "two-hat stick", DeviceKind::Joystick, JoystickType::FlightStick, 4, 8, 2}));
  DeviceState s = stick_state(0, 0);
  s.hats.assign(2, 0);
  m.update(1, s);
  m.step(kDt);
  EXPECT_EQ(m.head_pan(), (HeadPan{0, 0}));
  s.hats[1] = unsigned(HatDirection::Up) | unsigned(HatDirection::Left);  // diagonal: up and left
  m.update(1, s);
  m.step(kDt);
  EXPECT_EQ(m.head_pan(), (HeadPan{-1, 1}));
  EXPECT_EQ(m.controls().pitch_trim, 0.0);  // the first hat (trim) was not touched
  m.key_down(Key::Right, {.shift = true});   // the keys and the hat together: left and right cancel
  m.step(kDt);
  EXPECT_EQ(m.head_pan(), (HeadPan{0, 1}));
  EXPECT_EQ(m.controls().roll, 0.0);  // shift+arrow looks; it does not roll
  m.key_up(Key::Right);
  s.hats[1] = 0;
  m.update(1, s);
  m.step(kDt);
  EXPECT_EQ(m.head_pan(), (HeadPan{0, 0}));
  EXPECT_TRUE(m.take_events().empty());  // held actions, not events
}

TEST(Mixer, UnplugReleasesHeldButtons) {
  ControlMixer m;
  m.connect(1, linear_stick(kStickGuid));
  DeviceState s = stick_state(0, 0);
  s.hats[0] = unsigned(HatDirection::Up);  // trim nose down, running
  m.update(1, s);
  for (int i = 0; i < 10; ++i) m.step(kDt);
  m.disconnect(1);
  const double trim = m.controls().pitch_trim;
  for (int i = 0; i < 100; ++i) m.step(kDt);
  EXPECT_NEAR(trim, -0.02, kTol);
  EXPECT_EQ(m.controls().pitch_trim, trim);
}

TEST(Mixer, BrakesAreTheLargerOfToeBrakeAndKey) {
  DeviceMapping pedals;
  pedals.guid = kThrottleGuid;
  pedals.axes = {{0, AxisAction::BrakeLeft, {}, {}}, {1, AxisAction::BrakeRight, {}, {}}};
  ControlMixer m;
  m.connect(4, pedals);
  m.update(4, DeviceState{{0, -32768}, {}, {}});
  m.step(kDt);
  EXPECT_NEAR(m.controls().brake_left, 32768.0 / 65535.0, kTol);
  EXPECT_EQ(m.controls().brake_right, 0.0);
  m.key_down(Key::B);
  m.step(kDt);
  EXPECT_EQ(m.controls().brake_left, 1.0);
  EXPECT_EQ(m.controls().brake_right, 1.0);
}

TEST(Mixer, RemapTakesEffectAtOnce) {
  ControlMixer m;
  m.connect(1, linear_stick(kStickGuid));
  m.update(1, stick_state(0, 0, 0, 16384));
  DeviceMapping map = linear_stick(kStickGuid);
  map.axes = {{2, AxisAction::Pitch, {}, {}}};  // pitch on the twist, nothing else
  m.remap(map);
  m.step(kDt);
  EXPECT_NEAR(m.controls().pitch, 16384.0 / 32767.0, kTol);
  EXPECT_EQ(m.owner(AxisAction::Roll).guid, "");
  EXPECT_EQ(m.owner(AxisAction::Yaw).guid, "");
}

TEST(Mixer, ReadingsForUnknownDevicesOrMissingInputsAreIgnored) {
  ControlMixer m;
  m.update(42, stick_state(32767, 32767));
  m.connect(1, linear_stick(kStickGuid));
  m.update(1, DeviceState{{1000}, {}, {}});  // fewer axes than the mapping binds
  m.step(kDt);
  EXPECT_NEAR(m.controls().roll, 1000.0 / 32767.0, kTol);
  EXPECT_EQ(m.controls().pitch, 0.0);
}

}  // namespace
