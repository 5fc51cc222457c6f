#include "fdm/flight_controls.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fdm {

namespace {

// The member of Controls an axis names (const or not).
template <class C>
auto& field(C& c, ControlAxis a) {
  switch (a) {
    case ControlAxis::Pitch: return c.pitch;
    case ControlAxis::Roll: return c.roll;
    case ControlAxis::Yaw: return c.yaw;
    case ControlAxis::Flaps: return c.flaps;
    case ControlAxis::PitchTrim: return c.pitch_trim;
  }
  return c.pitch;  // not reached: every axis is listed
}

// The states: the "driven" flag, then one position per actuated channel in channel order.
constexpr std::size_t kDriven = 0;

}  // namespace

const char* to_string(ControlAxis a) {
  switch (a) {
    case ControlAxis::Pitch: return "pitch";
    case ControlAxis::Roll: return "roll";
    case ControlAxis::Yaw: return "yaw";
    case ControlAxis::Flaps: return "flaps";
    case ControlAxis::PitchTrim: return "pitch_trim";
  }
  return "?";
}

FlightControls::FlightControls(std::vector<SurfaceChannel> channels) : channels_(std::move(channels)) {
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j)
      if (channels_[j].axis == channels_[i].axis)
        throw std::invalid_argument(std::string("the channel of input \"") + to_string(channels_[i].axis) +
                                    "\" is given twice");
    if (const auto t = channels_[i].full_travel_s) {
      if (!(*t > 0.0) || !std::isfinite(*t))
        throw std::invalid_argument("a full-travel time must be a positive number of seconds");
      ++actuated_;
    }
  }
}

double FlightControls::command(const SurfaceChannel& ch, const Controls& pilot) const {
  const double input = field(pilot, ch.axis);
  // A finite input beyond the table is held at the stops; a non-finite one is a broken input and
  // goes through as it is, so the state shows it and the runtime's fault check names it (the
  // table would clamp a NaN to full travel and fly on with it).
  if (!std::isfinite(input)) return input;
  return ch.gearing ? (*ch.gearing)(input) : input;
}

Controls FlightControls::commanded(const Controls& pilot) const {
  Controls c = pilot;
  for (const auto& ch : channels_) field(c, ch.axis) = command(ch, pilot);
  return c;
}

Controls FlightControls::positions(const Controls& pilot, std::span<const double> states) const {
  const bool driven = states.size() >= state_count() && state_count() > 0 && states[kDriven] != 0.0;
  Controls c = pilot;
  std::size_t k = kDriven + 1;
  for (const auto& ch : channels_) {
    const bool actuated = ch.full_travel_s.has_value();
    field(c, ch.axis) = actuated && driven ? states[k] : command(ch, pilot);
    if (actuated) ++k;
  }
  return c;
}

void FlightControls::advance(const Controls& pilot, std::span<double> states, double dt_s) const {
  if (state_count() == 0 || states.size() < state_count()) return;
  const bool first = states[kDriven] == 0.0;
  std::size_t k = kDriven + 1;
  for (const auto& ch : channels_) {
    if (!ch.full_travel_s) continue;
    const double target = command(ch, pilot);
    // The travel spans two units (-1..1), or one for a surface that moves one way only (flaps):
    // either way the full-travel time is for the surface's whole range, 0..1 for flaps.
    const double span = ch.axis == ControlAxis::Flaps ? 1.0 : 2.0;
    const double max_move = span * dt_s / *ch.full_travel_s;
    double& pos = states[k++];
    pos = first ? target : pos + std::clamp(target - pos, -max_move, max_move);
  }
  states[kDriven] = 1.0;
}

}  // namespace fdm
