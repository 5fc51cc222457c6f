#pragma once
// From a raw device axis reading to an action value, in four stages:
//   1. calibration: the raw range [raw_min, raw_max] with its rest position raw_centre maps to
//      -1..0..+1 (centred actions, piecewise linear on each side of the centre) or to 0..1
//      (one-sided actions, where raw_centre is unused);
//   2. inversion: x -> -x (centred) or u -> 1 - u (one-sided);
//   3. dead zone d: |x| < d gives 0, the rest is rescaled to reach 1 at full travel,
//      x -> sign(x) (|x| - d) / (1 - d); a one-sided axis has its dead zone at the low end;
//   4. exponential curve e (the radio-control "expo"): y = (1 - e) x + e x^3, which keeps the
//      end points and lowers the slope at the centre to 1 - e for fine control.
// `shape` is stages 2 to 4 on an already normalized value, for a curve preview in a dialog.
#include <cstdint>

namespace flightsim::input {

struct AxisCalibration {
  int raw_min = -32768;
  int raw_centre = 0;
  int raw_max = 32767;
  bool operator==(const AxisCalibration&) const = default;
};

struct AxisCurve {
  bool invert = false;
  double dead_zone = 0.0;  // 0 .. kMaxDeadZone
  double expo = 0.0;       // 0 (linear) .. 1 (pure cubic)
  bool operator==(const AxisCurve&) const = default;
};

inline constexpr double kMaxDeadZone = 0.9;
inline constexpr int kRawAxisMin = -32768;
inline constexpr int kRawAxisMax = 32767;

/// Stage 1: a clamped value in -1..1 (bipolar) or 0..1.
double normalize(const AxisCalibration& cal, int raw, bool bipolar);
/// Stages 2 to 4 on a value in -1..1 (bipolar) or 0..1.
double shape(const AxisCurve& curve, double normalized, bool bipolar);
/// All four stages.
inline double evaluate(const AxisCalibration& cal, const AxisCurve& curve, int raw, bool bipolar) {
  return shape(curve, normalize(cal, raw, bipolar), bipolar);
}

/// Calibration from observed extremes and a rest position (a dialog's "move the axis to both
/// ends, then let go"). The centre is kept strictly inside the range; a range of less than two
/// counts gives the full default range.
AxisCalibration calibrate(int observed_min, int observed_max, int rest);

}  // namespace flightsim::input
