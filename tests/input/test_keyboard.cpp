// Keyboard flying through the mixer with no device: ramps at the rates of digital_controls.h,
// recentring of ailerons and rudder, levers that stay, brakes, flaps notches and the events.
// Values are sums of n equal steps of rate * dt: exact up to n rounding errors of 1e-16, so
// 1e-12 is a safe tolerance.
#include <limits>

#include <gtest/gtest.h>

#include "flightsim/input/control_mixer.h"
#include "flightsim/input/default_mappings.h"

namespace {

using namespace flightsim::input;
constexpr double kDt = 0.01;
constexpr double kTol = 1e-12;

void run(ControlMixer& m, double seconds) {
  for (int i = 0, n = static_cast<int>(seconds / kDt + 0.5); i < n; ++i) m.step(kDt);
}

TEST(Keyboard, ElevatorKeysRampAndTheElevatorStaysWhereItIsLeft) {
  ControlMixer m;
  m.key_down(Key::Up);  // stick forward
  run(m, 0.5);
  EXPECT_NEAR(m.controls().pitch, -0.5, kTol);
  m.key_up(Key::Up);
  run(m, 1.0);
  EXPECT_NEAR(m.controls().pitch, -0.5, kTol);
  m.key_down(Key::Kp2);  // stick back, the numpad twin of Down
  run(m, 3.0);
  EXPECT_EQ(m.controls().pitch, 1.0);  // clamped at full travel
  m.key_up(Key::Kp2);
  m.key_down(Key::Kp5);  // centre
  m.step(kDt);
  EXPECT_EQ(m.controls().pitch, 0.0);
}

// Holds `key` for `held_s`, then checks the ramp and the spring back to centre at 2 per second.
void expect_ramp_then_recentre(Key key, double fdm::Controls::*axis, double sign, double held_s) {
  ControlMixer m;
  m.key_down(key);
  run(m, held_s);
  EXPECT_NEAR(m.controls().*axis, sign * held_s, kTol) << name(key);
  m.key_up(key);
  run(m, held_s / 4);
  EXPECT_NEAR(m.controls().*axis, sign * held_s / 2, 1e-9) << name(key);
  run(m, held_s / 4);
  EXPECT_NEAR(m.controls().*axis, 0.0, 1e-12) << name(key);
  m.step(kDt);  // the step that would pass the centre stops on it, exactly
  EXPECT_EQ(m.controls().*axis, 0.0) << name(key);
  run(m, 0.5);
  EXPECT_EQ(m.controls().*axis, 0.0) << name(key);
}

TEST(Keyboard, AileronsAndRudderRecentreWhenReleased) {
  expect_ramp_then_recentre(Key::Right, &fdm::Controls::roll, 1.0, 0.4);
  expect_ramp_then_recentre(Key::Kp4, &fdm::Controls::roll, -1.0, 0.2);
  expect_ramp_then_recentre(Key::Kp0, &fdm::Controls::yaw, -1.0, 0.4);
  expect_ramp_then_recentre(Key::KpEnter, &fdm::Controls::yaw, 1.0, 0.8);
}

TEST(Keyboard, LeftAndRightTogetherCancel) {
  ControlMixer m;
  m.key_down(Key::Left);
  m.key_down(Key::Kp6);
  run(m, 0.5);
  EXPECT_EQ(m.controls().roll, 0.0);
}

TEST(Keyboard, ThrottleMixtureAndTrimMoveAtTheirRatesAndStay) {
  ControlMixer m;
  m.key_down(Key::PageUp);
  run(m, 1.0);
  m.key_up(Key::PageUp);
  run(m, 1.0);
  EXPECT_NEAR(m.controls().throttle, 0.5, kTol);  // 0.5 per second
  m.key_down(Key::M);  // leaner
  run(m, 0.4);
  m.key_up(Key::M);
  EXPECT_NEAR(m.controls().mixture, 0.8, kTol);
  m.key_down(Key::End);  // trim nose up
  run(m, 1.0);
  m.key_up(Key::End);
  run(m, 1.0);
  EXPECT_NEAR(m.controls().pitch_trim, 0.2, kTol);  // 0.2 per second
  m.key_down(Key::Kp3);
  run(m, 5.0);
  EXPECT_EQ(m.controls().throttle, 0.0);  // clamped at idle
}

TEST(Keyboard, HelicopterThrottleKeysMoveTheCollective) {
  ControlMixer m(DigitalRates{}, LeverKeys::Collective);
  m.key_down(Key::Kp9);
  run(m, 0.6);
  EXPECT_NEAR(m.controls().collective, 0.3, kTol);
  EXPECT_EQ(m.controls().throttle, 0.0);
}

TEST(Keyboard, BrakesAreOnWhileHeld) {
  ControlMixer m;
  m.key_down(Key::B);
  m.step(kDt);
  EXPECT_EQ(m.controls().brake_left, 1.0);
  EXPECT_EQ(m.controls().brake_right, 1.0);
  m.key_up(Key::B);
  m.key_down(Key::Comma);
  m.step(kDt);
  EXPECT_EQ(m.controls().brake_left, 1.0);
  EXPECT_EQ(m.controls().brake_right, 0.0);
  m.key_up(Key::Comma);
  m.step(kDt);
  EXPECT_EQ(m.controls().brake_left, 0.0);
}

TEST(Keyboard, FlapsMoveOneNotchPerPress) {
  ControlMixer m;
  m.key_down(Key::F);
  m.key_down(Key::F);  // auto-repeat of a held key: still one notch
  m.step(kDt);
  EXPECT_NEAR(m.controls().flaps, 1.0 / 3.0, kTol);
  m.key_up(Key::F);
  for (int i = 0; i < 5; ++i) {
    m.key_down(Key::RightBracket);
    m.key_up(Key::RightBracket);
  }
  m.step(kDt);
  EXPECT_EQ(m.controls().flaps, 1.0);
  m.key_down(Key::F, {.shift = true});
  m.step(kDt);
  EXPECT_NEAR(m.controls().flaps, 2.0 / 3.0, kTol);
  const auto events = m.take_events();
  ASSERT_EQ(events.size(), 7u);  // 1 + 5 presses down (two at the stop) + 1 up
  EXPECT_EQ(events.front().action, ButtonAction::FlapsDown);
  EXPECT_EQ(events.back().action, ButtonAction::FlapsUp);
  EXPECT_NEAR(events.back().value, 2.0 / 3.0, kTol);
  EXPECT_TRUE(m.take_events().empty());
}

TEST(Keyboard, CommandKeysBecomeEvents) {
  ControlMixer m;
  const struct {
    Key key;
    Modifiers mods;
    ButtonAction action;
    double value;
  } cases[] = {{Key::P, {}, ButtonAction::Pause, 0.0},
               {Key::V, {}, ButtonAction::ViewNext, 0.0},
               {Key::A, {}, ButtonAction::TimeFaster, 0.0},
               {Key::A, {.shift = true}, ButtonAction::TimeSlower, 0.0},
               {Key::R, {.ctrl = true}, ButtonAction::Record, 0.0},
               {Key::Escape, {.shift = true}, ButtonAction::Reset, 0.0},
               {Key::B, {.shift = true}, ButtonAction::ParkingBrake, 1.0}};
  for (const auto& c : cases) {
    m.key_down(c.key, c.mods);
    m.key_up(c.key);
    const auto e = m.take_events();
    ASSERT_EQ(e.size(), 1u) << name(c.key);
    EXPECT_EQ(e[0].action, c.action) << name(c.key);
    EXPECT_EQ(e[0].value, c.value) << name(c.key);
  }
  m.step(kDt);
  EXPECT_TRUE(m.controls().parking_brake);
  m.key_down(Key::Escape);  // plain Escape does nothing (reset needs shift)
  m.key_down(Key::Q);
  EXPECT_TRUE(m.take_events().empty());
}

TEST(Keyboard, ReleaseAllStopsEveryRamp) {
  ControlMixer m;
  m.key_down(Key::PageUp);
  m.key_down(Key::Left);
  run(m, 0.2);
  m.release_keys();  // the window lost focus
  run(m, 1.0);
  EXPECT_NEAR(m.controls().throttle, 0.1, kTol);
  EXPECT_EQ(m.controls().roll, 0.0);
}

TEST(Keyboard, EveryKeyNameRoundTrips) {
  for (int i = 0; i < kKeyCount; ++i) {
    const auto k = static_cast<Key>(i);
    ASSERT_FALSE(name(k).empty());
    EXPECT_EQ(key_from_name(name(k)), k);
  }
  EXPECT_EQ(key_from_name("kp_enter"), Key::KpEnter);
  EXPECT_EQ(key_from_name("nope"), std::nullopt);
}

// A trimmed start's settings: the keys carry on from them.
fdm::Controls trimmed_start() {
  fdm::Controls c;
  c.pitch = -0.1;
  c.roll = 0.04;  // a trim's small aileron: the sprung keys do not take it
  c.throttle = 0.6;
  c.pitch_trim = 0.15;
  c.flaps = 1.0 / 3.0;
  c.parking_brake = true;
  return c;
}

TEST(Keyboard, StartValuesAreWhereTheKeysCarryOnFrom) {
  ControlMixer m;
  m.set_values(trimmed_start());
  m.step(kDt);
  EXPECT_EQ(m.controls().throttle, 0.6);
  EXPECT_EQ(m.controls().pitch, -0.1);
  EXPECT_EQ(m.controls().pitch_trim, 0.15);
  EXPECT_TRUE(m.controls().parking_brake);
  EXPECT_EQ(m.controls().roll, 0.0);  // sprung: stays centred
  m.key_down(Key::PageUp);
  run(m, 0.4);
  EXPECT_NEAR(m.controls().throttle, 0.6 + 0.5 * 0.4, kTol);  // 0.5 per second from 0.6, not from 0
  m.key_up(Key::PageUp);
  m.key_down(Key::F);  // one notch on from the start's first notch
  m.step(kDt);
  EXPECT_NEAR(m.controls().flaps, 2.0 / 3.0, kTol);
  m.key_down(Key::B, {true, false});  // the parking brake toggles off from the start's "set"
  m.step(kDt);
  EXPECT_FALSE(m.controls().parking_brake);
}

TEST(Keyboard, StartValuesLeaveTheAxesADeviceDrives) {
  ControlMixer m;
  DeviceMapping stick = default_mapping({std::string(32, 'a'), "stick", DeviceKind::Joystick,
                                         JoystickType::FlightStick, 4, 8, 1});
  m.connect(1, stick);
  DeviceState s;
  s.axes = {0, 0, 0, 0};
  s.buttons.assign(8, 0);
  s.hats.assign(1, 0);
  m.update(1, s);
  m.set_values(trimmed_start());
  m.step(kDt);
  EXPECT_EQ(m.controls().pitch, 0.0);  // the stick is centred, and the stick drives pitch
  EXPECT_EQ(m.controls().pitch_trim, 0.15);  // buttons and keys only
}

TEST(Keyboard, AStartValueThatIsNotANumberLeavesItsControlWhereItIs) {
  ControlMixer m;
  m.set_values(trimmed_start());
  fdm::Controls broken = trimmed_start();
  broken.throttle = std::numeric_limits<double>::quiet_NaN();
  broken.pitch_trim = std::numeric_limits<double>::infinity();
  broken.pitch = -0.2;  // a good value beside the bad ones is taken
  m.set_values(broken);
  m.step(kDt);
  EXPECT_EQ(m.controls().throttle, 0.6);
  EXPECT_EQ(m.controls().pitch_trim, 0.15);
  EXPECT_EQ(m.controls().pitch, -0.2);
}

TEST(Keyboard, TheMixerSaysWhatTheLeverKeysMove) {
  EXPECT_EQ(ControlMixer().levers(), LeverKeys::Throttle);
  EXPECT_EQ(ControlMixer(DigitalRates{}, LeverKeys::Collective).levers(), LeverKeys::Collective);
}

}  // namespace
