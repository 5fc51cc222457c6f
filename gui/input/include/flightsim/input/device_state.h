#pragma once
// One poll's raw readings of a device: axes -32768..32767 (controller triggers 0..32767),
// buttons 0/1, hats as SDL_HAT_* bit masks. For a controller the indices are SDL's
// game-controller axes and buttons (see mapping.h), and there are no hats.
#include <cstdint>
#include <vector>

namespace flightsim::input {

struct DeviceState {
  std::vector<int> axes;
  std::vector<std::uint8_t> buttons;
  std::vector<std::uint8_t> hats;
  bool operator==(const DeviceState&) const = default;
};

/// SDL's instance id of an open device: unique for the process, never reused.
using DeviceId = std::int32_t;

}  // namespace flightsim::input
