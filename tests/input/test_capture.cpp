// Press-to-assign: the first input that moves clearly from the state at the click is the one to
// bind; noise, resting offsets and inputs already pressed at the click do not count.
#include <gtest/gtest.h>

#include "flightsim/input/capture.h"

namespace {

using namespace flightsim::input;
using K = CapturedInput::Kind;

DeviceState rest() { return DeviceState{{0, -32768, 1200}, {0, 1, 0}, {0}}; }

TEST(Capture, NothingMovedNothingCaptured) {
  const InputCapture c(rest());
  EXPECT_EQ(c.feed(rest()), std::nullopt);
  DeviceState noisy = rest();
  noisy.axes[0] = InputCapture::kAxisThreshold;  // exactly the threshold: not yet
  noisy.axes[2] = 1200 - 9000;
  EXPECT_EQ(c.feed(noisy), std::nullopt);
}

TEST(Capture, AnAxisMovedFarEnoughIsCaptured) {
  const InputCapture c(rest());
  DeviceState s = rest();
  s.axes[1] = -32768 + InputCapture::kAxisThreshold + 1;  // a throttle lever moved from its stop
  EXPECT_EQ(c.feed(s), (CapturedInput{K::Axis, 1}));
}

TEST(Capture, AButtonGoingDownIsCapturedButNotOneHeldAtTheClick) {
  const InputCapture c(rest());
  DeviceState s = rest();
  s.buttons[1] = 1;  // held since the click
  EXPECT_EQ(c.feed(s), std::nullopt);
  s.buttons[2] = 1;
  s.axes[0] = 32767;  // a button wins over an axis moved at the same time (pressing it shakes the stick)
  EXPECT_EQ(c.feed(s), (CapturedInput{K::Button, 2}));
}

TEST(Capture, AHatDirectionIsCaptured) {
  const InputCapture c(rest());
  DeviceState s = rest();
  s.hats[0] = unsigned(HatDirection::Left);
  EXPECT_EQ(c.feed(s), (CapturedInput{K::Hat, 0, HatDirection::Left}));
}

TEST(Capture, InputsTheBaselineLacksCountFromRest) {
  const InputCapture c(DeviceState{});
  EXPECT_EQ(c.feed(rest()), (CapturedInput{K::Button, 1}));
}

}  // namespace
