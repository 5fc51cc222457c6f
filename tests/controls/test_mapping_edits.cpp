// The dialog's mapping edits without widgets: one input drives one action, an action keeps its
// curve and an axis its calibration when they move, names as the user reads them, and the
// calibration by moving an axis.
#include <gtest/gtest.h>

#include "flightsim/controls/axis_calibrator.h"
#include "flightsim/controls/mapping_edits.h"

namespace {

using namespace flightsim::controls;
using flightsim::input::AxisBinding;
using flightsim::input::HatDirection;
using Kind = CapturedInput::Kind;

DeviceMapping stick() {
  DeviceMapping m;
  m.guid = std::string(32, 'b');
  m.axes = {{0, AxisAction::Roll, {-30000, 100, 31000}, {false, 0.05, 0.3}},
            {1, AxisAction::Pitch, {}, {true, 0.1, 0.5}},
            {3, AxisAction::Throttle, {-32000, 0, 32000}, {true, 0.0, 0.0}}};
  m.buttons = {{0, ButtonAction::Brakes}, {1, ButtonAction::ViewNext}};
  m.hats = {{0, HatDirection::Up, ButtonAction::TrimDown}};
  return m;
}

TEST(MappingEdits, AssigningAnAxisKeepsTheActionsCurveAndTheAxissCalibration) {
  DeviceMapping m = stick();
  assign_axis(m, AxisAction::Pitch, 3);  // the throttle lever becomes the pitch axis
  const AxisBinding* pitch = find_axis(m, AxisAction::Pitch);
  ASSERT_NE(pitch, nullptr);
  EXPECT_EQ(pitch->axis, 3);
  EXPECT_EQ(pitch->curve, (flightsim::input::AxisCurve{true, 0.1, 0.5}));         // pitch's
  EXPECT_EQ(pitch->calibration, (flightsim::input::AxisCalibration{-32000, 0, 32000}));  // axis 3's
  EXPECT_EQ(find_axis(m, AxisAction::Throttle), nullptr);  // axis 3 no longer drives it
  EXPECT_EQ(m.axes.size(), 2u);                            // axis 1 is free
  EXPECT_EQ(find_axis(m, AxisAction::Roll)->axis, 0);      // untouched
}

TEST(MappingEdits, AssigningANewActionStartsLinearOnTheDefaultRange) {
  DeviceMapping m = stick();
  assign_axis(m, AxisAction::Yaw, 2);
  const AxisBinding* yaw = find_axis(m, AxisAction::Yaw);
  ASSERT_NE(yaw, nullptr);
  EXPECT_EQ(yaw->curve, flightsim::input::AxisCurve{});
  EXPECT_EQ(yaw->calibration, flightsim::input::AxisCalibration{});
  EXPECT_EQ(m.axes.size(), 4u);
}

TEST(MappingEdits, AssigningAButtonOrHatTakesItFromItsFormerAction) {
  DeviceMapping m = stick();
  assign_button(m, ButtonAction::Pause, {Kind::Button, 1});
  EXPECT_TRUE(button_inputs(m, ButtonAction::ViewNext).empty());
  ASSERT_EQ(button_inputs(m, ButtonAction::Pause).size(), 1u);
  EXPECT_EQ(button_inputs(m, ButtonAction::Pause)[0], (CapturedInput{Kind::Button, 1}));

  assign_button(m, ButtonAction::Pause, {Kind::Hat, 0, HatDirection::Up});  // replaces button 1
  EXPECT_TRUE(button_inputs(m, ButtonAction::TrimDown).empty());
  EXPECT_EQ(button_inputs(m, ButtonAction::Pause), (std::vector<CapturedInput>{{Kind::Hat, 0, HatDirection::Up}}));
  EXPECT_EQ(m.buttons.size(), 1u);  // brakes on button 0 only

  assign_button(m, ButtonAction::Pause, {Kind::Axis, 2});  // not a button: nothing changes
  EXPECT_EQ(button_inputs(m, ButtonAction::Pause).size(), 1u);
}

TEST(MappingEdits, ClearUnbindsEveryInputOfTheAction) {
  DeviceMapping m = stick();
  m.buttons.push_back({5, ButtonAction::TrimDown});
  clear(m, ButtonAction::TrimDown);
  EXPECT_TRUE(button_inputs(m, ButtonAction::TrimDown).empty());
  EXPECT_TRUE(m.hats.empty());
  clear(m, AxisAction::Roll);
  EXPECT_EQ(find_axis(m, AxisAction::Roll), nullptr);
}

TEST(MappingEdits, PressedReadsButtonsAndHatDirections) {
  DeviceState s;
  s.buttons = {0, 1};
  s.hats = {static_cast<std::uint8_t>(unsigned(HatDirection::Up) | unsigned(HatDirection::Left))};
  EXPECT_TRUE(is_pressed(s, {Kind::Button, 1}));
  EXPECT_FALSE(is_pressed(s, {Kind::Button, 0}));
  EXPECT_FALSE(is_pressed(s, {Kind::Button, 7}));  // the device has no button 7
  EXPECT_TRUE(is_pressed(s, {Kind::Hat, 0, HatDirection::Left}));
  EXPECT_FALSE(is_pressed(s, {Kind::Hat, 0, HatDirection::Down}));
  EXPECT_FALSE(is_pressed(s, {Kind::Hat, 1, HatDirection::Up}));
}

TEST(MappingEdits, LabelsNameJoystickInputsByNumberAndControllerInputsBySdlsNames) {
  EXPECT_EQ(input_label(DeviceKind::Joystick, {Kind::Axis, 3}), "axis 3");
  EXPECT_EQ(input_label(DeviceKind::Joystick, {Kind::Button, 0}), "button 0");
  EXPECT_EQ(input_label(DeviceKind::Joystick, {Kind::Hat, 0, HatDirection::Left}), "hat 0 left");
  EXPECT_EQ(input_label(DeviceKind::Controller, {Kind::Axis, 1}), "lefty");
  EXPECT_EQ(input_label(DeviceKind::Controller, {Kind::Button, 0}), "a");
  EXPECT_EQ(action_label(AxisAction::Pitch), "Pitch (elevator)");
  EXPECT_EQ(action_label(ButtonAction::TrimUp), "Trim nose up");
  EXPECT_EQ(action_label(ButtonAction::TimeSlower), "Time slower");
  EXPECT_EQ(action_label(ButtonAction::LookDown), "Look down");  // the last of the list
}

TEST(AxisCalibrator, TakesTheRangeSeenAndTheRestingPositionAsTheCentre) {
  AxisCalibrator c(200);
  for (int raw : {-5000, -21000, 3000, 29500, 12000}) c.feed(raw);
  EXPECT_EQ(c.finish(400), (flightsim::input::AxisCalibration{-21000, 400, 29500}));
  AxisCalibrator still(100);  // never moved: the default range, not a division by zero later
  EXPECT_EQ(still.finish(100), flightsim::input::AxisCalibration{});
}

}  // namespace
