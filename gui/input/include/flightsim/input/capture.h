#pragma once
// Press-to-assign: the dialog takes a device's state when the user clicks "assign", then feeds
// each new state; the first input that moves clearly is the one to bind. An axis must move by
// more than a quarter of its full range (so noise and a resting offset never count), a button
// must go down, a hat must leave its rest position.
#include <optional>

#include "flightsim/input/device_state.h"
#include "flightsim/input/mapping.h"

namespace flightsim::input {

struct CapturedInput {
  enum class Kind { Axis, Button, Hat } kind = Kind::Axis;
  int index = 0;
  HatDirection direction = HatDirection::Up;  // for a hat
  bool operator==(const CapturedInput&) const = default;
};

class InputCapture {
 public:
  static constexpr int kAxisThreshold = 16384;  // a quarter of the 65535 raw range
  explicit InputCapture(DeviceState baseline) : baseline_(std::move(baseline)) {}
  std::optional<CapturedInput> feed(const DeviceState& now) const;

 private:
  DeviceState baseline_;
};

}  // namespace flightsim::input
