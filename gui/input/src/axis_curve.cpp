#include "flightsim/input/axis_curve.h"

#include <algorithm>
#include <cmath>

namespace flightsim::input {
namespace {

double clamp_unit(double x, bool bipolar) { return std::clamp(x, bipolar ? -1.0 : 0.0, 1.0); }

// Raw value relative to the centre, divided by the travel on its side (never by zero).
double side_fraction(double offset, double travel) { return travel > 0.0 ? offset / travel : 0.0; }

}  // namespace

double normalize(const AxisCalibration& cal, int raw, bool bipolar) {
  const double r = raw;
  if (!bipolar) return clamp_unit(side_fraction(r - cal.raw_min, double(cal.raw_max) - cal.raw_min), false);
  const double offset = r - cal.raw_centre;
  const double travel = offset >= 0.0 ? double(cal.raw_max) - cal.raw_centre : double(cal.raw_centre) - cal.raw_min;
  return clamp_unit(side_fraction(offset, travel), true);
}

double shape(const AxisCurve& curve, double normalized, bool bipolar) {
  double x = clamp_unit(normalized, bipolar);
  if (curve.invert) x = bipolar ? -x : 1.0 - x;
  const double d = std::clamp(curve.dead_zone, 0.0, kMaxDeadZone);
  const double mag = std::abs(x);
  const double live = mag < d ? 0.0 : (mag - d) / (1.0 - d);
  const double e = std::clamp(curve.expo, 0.0, 1.0);
  const double y = (1.0 - e) * live + e * live * live * live;
  return std::copysign(y, x) + 0.0;  // + 0.0 turns -0 into 0
}

AxisCalibration calibrate(int observed_min, int observed_max, int rest) {
  if (observed_max - observed_min < 2) return {};
  return {observed_min, std::clamp(rest, observed_min + 1, observed_max - 1), observed_max};
}

}  // namespace flightsim::input
