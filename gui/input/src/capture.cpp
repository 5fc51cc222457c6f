#include "flightsim/input/capture.h"

#include <cstdlib>

namespace flightsim::input {

std::optional<CapturedInput> InputCapture::feed(const DeviceState& now) const {
  using K = CapturedInput::Kind;
  for (std::size_t i = 0; i < now.buttons.size(); ++i)
    if (now.buttons[i] && !(i < baseline_.buttons.size() && baseline_.buttons[i])) return CapturedInput{K::Button, int(i)};
  for (std::size_t i = 0; i < now.hats.size(); ++i) {
    const unsigned was = i < baseline_.hats.size() ? baseline_.hats[i] : 0u;
    for (HatDirection d : {HatDirection::Up, HatDirection::Right, HatDirection::Down, HatDirection::Left})
      if ((now.hats[i] & unsigned(d)) && !(was & unsigned(d))) return CapturedInput{K::Hat, int(i), d};
  }
  for (std::size_t i = 0; i < now.axes.size(); ++i) {
    const int was = i < baseline_.axes.size() ? baseline_.axes[i] : 0;
    if (std::abs(now.axes[i] - was) > kAxisThreshold) return CapturedInput{K::Axis, int(i)};
  }
  return std::nullopt;
}

}  // namespace flightsim::input
