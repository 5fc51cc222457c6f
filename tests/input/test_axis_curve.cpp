// Axis calibration, inversion, dead zone and expo against the formulas of axis_curve.h. The
// expected values are computed by hand; a few arithmetic operations on doubles round to within
// 1e-12 of them.
#include <gtest/gtest.h>

#include "flightsim/input/axis_curve.h"

namespace {

using namespace flightsim::input;
constexpr double kTol = 1e-12;

TEST(AxisCurve, DefaultCalibrationMapsTheRawRangeOnEachSideOfZero) {
  const AxisCalibration cal;
  EXPECT_NEAR(normalize(cal, 32767, true), 1.0, kTol);
  EXPECT_NEAR(normalize(cal, -32768, true), -1.0, kTol);
  EXPECT_NEAR(normalize(cal, -16384, true), -0.5, kTol);        // -16384 / 32768
  EXPECT_NEAR(normalize(cal, 16384, true), 16384.0 / 32767.0, kTol);
  EXPECT_EQ(normalize(cal, 0, true), 0.0);
  EXPECT_NEAR(normalize(cal, 0, false), 32768.0 / 65535.0, kTol);  // one-sided: (raw - min) / (max - min)
}

TEST(AxisCurve, CalibrationMovesTheCentreAndScalesEachSide) {
  const AxisCalibration cal{-20000, 1000, 30000};
  EXPECT_NEAR(normalize(cal, 15500, true), 0.5, kTol);   // 14500 / 29000
  EXPECT_NEAR(normalize(cal, -9500, true), -0.5, kTol);  // -10500 / 21000
  EXPECT_EQ(normalize(cal, 1000, true), 0.0);
  EXPECT_EQ(normalize(cal, 32000, true), 1.0);    // beyond the calibrated end: clamped
  EXPECT_EQ(normalize(cal, -32768, true), -1.0);
  EXPECT_NEAR(normalize(cal, 5000, false), 0.5, kTol);  // (5000 + 20000) / 50000
  EXPECT_EQ(normalize(cal, -30000, false), 0.0);
}

TEST(AxisCurve, InversionMirrorsCentredAndFlipsOneSidedAxes) {
  const AxisCurve inv{true, 0.0, 0.0};
  EXPECT_NEAR(shape(inv, 0.3, true), -0.3, kTol);
  EXPECT_NEAR(shape(inv, -1.0, true), 1.0, kTol);
  EXPECT_NEAR(shape(inv, 0.25, false), 0.75, kTol);
  EXPECT_NEAR(shape(inv, 0.0, false), 1.0, kTol);  // a throttle lever pulled back (raw min) reads full when inverted
}

TEST(AxisCurve, DeadZoneZeroesTheCentreAndRescalesTheRest) {
  const AxisCurve dz{false, 0.1, 0.0};
  EXPECT_EQ(shape(dz, 0.05, true), 0.0);
  EXPECT_EQ(shape(dz, -0.099, true), 0.0);
  EXPECT_NEAR(shape(dz, 0.55, true), 0.5, kTol);   // (0.55 - 0.1) / 0.9
  EXPECT_NEAR(shape(dz, -0.55, true), -0.5, kTol);
  EXPECT_NEAR(shape(dz, 1.0, true), 1.0, kTol);    // full travel still reaches 1
  EXPECT_EQ(shape(dz, 0.08, false), 0.0);          // one-sided: dead zone at the low end
  EXPECT_NEAR(shape(dz, 0.775, false), 0.75, kTol);
}

TEST(AxisCurve, ExpoIsTheCubicBlendWithTheCentreSlopeReduced) {
  const AxisCurve ex{false, 0.0, 0.5};
  EXPECT_NEAR(shape(ex, 0.5, true), 0.3125, kTol);  // 0.5 * 0.5 + 0.5 * 0.125
  EXPECT_NEAR(shape(ex, -0.5, true), -0.3125, kTol);
  EXPECT_NEAR(shape(ex, 1.0, true), 1.0, kTol);
  // Slope at the centre 1 - e: the central difference of a cubic over +-h is exact up to
  // e h^2 = 5e-7 for h = 1e-3.
  const double h = 1e-3;
  EXPECT_NEAR((shape(ex, h, true) - shape(ex, -h, true)) / (2 * h), 0.5, 1e-6);
  EXPECT_NEAR(shape(AxisCurve{false, 0.0, 1.0}, 0.5, true), 0.125, kTol);  // pure cubic
}

TEST(AxisCurve, TheStagesComposeInOrder) {
  // raw 15500 on the calibration above is 0.5; inverted -0.5; dead zone 0.2 gives -0.375;
  // expo 0.4 gives -(0.6 * 0.375 + 0.4 * 0.375^3) = -0.24609375.
  const AxisCalibration cal{-20000, 1000, 30000};
  const AxisCurve curve{true, 0.2, 0.4};
  EXPECT_NEAR(evaluate(cal, curve, 15500, true), -0.24609375, kTol);
}

TEST(AxisCurve, OutOfRangeSettingsAreClampedNotTrusted) {
  EXPECT_NEAR(shape(AxisCurve{false, 5.0, 0.0}, 0.95, true), 0.5, kTol);  // dead zone clamped to 0.9
  EXPECT_NEAR(shape(AxisCurve{false, 0.0, 7.0}, 0.5, true), 0.125, kTol);  // expo clamped to 1
  EXPECT_EQ(shape(AxisCurve{}, 3.0, true), 1.0);
  EXPECT_EQ(shape(AxisCurve{}, -3.0, false), 0.0);
}

TEST(AxisCurve, DegenerateCalibrationFallsBackToTheFullRange) {
  const AxisCalibration c = calibrate(500, 501, 500);
  EXPECT_EQ(c.raw_min, kRawAxisMin);
  EXPECT_EQ(c.raw_max, kRawAxisMax);
  const AxisCalibration d = calibrate(-1000, 3000, 9999);
  EXPECT_EQ(d.raw_min, -1000);
  EXPECT_EQ(d.raw_centre, 2999);  // rest clamped inside the range, so both sides have travel
  EXPECT_EQ(d.raw_max, 3000);
}

}  // namespace
