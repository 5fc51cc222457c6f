// The window's units: conversions against the exact definitions (1 kt = 1852 m / h, 1 ft =
// 0.3048 m), the status bar's text in both systems, the settings' names.
#include <gtest/gtest.h>

#include "flightsim/window/units.h"

namespace flightsim::window {
namespace {

constexpr double kTol = 1e-9;  // a division or two of exact decimal constants

TEST(Units, ConversionsFollowTheDefinitions) {
  EXPECT_NEAR(speed(1852.0 / 3600.0 * 100.0, Units::Aviation).value, 100.0, kTol);
  EXPECT_STREQ(speed(1.0, Units::Aviation).unit, "kt");
  EXPECT_NEAR(speed(25.0, Units::Metric).value, 90.0, kTol);
  EXPECT_STREQ(speed(1.0, Units::Metric).unit, "km/h");
  EXPECT_NEAR(altitude(304.8, Units::Aviation).value, 1000.0, kTol);
  EXPECT_NEAR(altitude(304.8, Units::Metric).value, 304.8, kTol);
  EXPECT_NEAR(vertical_speed(0.3048 * 500.0 / 60.0, Units::Aviation).value, 500.0, kTol);  // 500 ft/min
  EXPECT_STREQ(vertical_speed(1.0, Units::Aviation).unit, "ft/min");
  EXPECT_NEAR(vertical_speed(2.5, Units::Metric).value, 2.5, kTol);
}

TEST(Units, TheStatusBarSaysTheAirDataInTheChosenUnits) {
  fdm::rt::Snapshot s;
  s.instruments.indicated_airspeed_mps = 50.0;  // 97.19 kt, 180 km/h
  s.instruments.pressure_altitude_m = 609.6;    // 2000 ft
  s.instruments.vertical_speed_mps = -2.54;     // -500 ft/min
  EXPECT_EQ(air_data_text(s, Units::Aviation), "IAS 97 kt · 2000 ft · VS -500 ft/min");
  EXPECT_EQ(air_data_text(s, Units::Metric), "IAS 180 km/h · 610 m · VS -2.5 m/s");
  // Standing on the runway the vertical speed jitters around zero: never "-0".
  s.instruments.vertical_speed_mps = -1e-4;  // -0.02 ft/min
  EXPECT_EQ(air_data_text(s, Units::Aviation), "IAS 97 kt · 2000 ft · VS +0 ft/min");
  EXPECT_EQ(air_data_text(s, Units::Metric), "IAS 180 km/h · 610 m · VS +0.0 m/s");
}

TEST(Units, NamesForTheSettingsRoundTripAndAnythingElseIsRefused) {
  for (Units u : {Units::Aviation, Units::Metric}) EXPECT_EQ(units_from_name(units_name(u)), u);
  EXPECT_EQ(units_from_name("imperial"), std::nullopt);
  EXPECT_EQ(units_from_name(""), std::nullopt);
}

}  // namespace
}  // namespace flightsim::window
