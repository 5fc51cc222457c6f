// The panel widget: built from each aircraft's panel.xml, fed with snapshots (dynamics advanced by
// simulated time, reset when time goes back), rendered to PNG for people to look at.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include <QDir>

#include "fdm/file_error.h"
#include "flightsim/instruments/altimeter_gauge.h"
#include "flightsim/instruments/gauge.h"
#include "flightsim/instruments/instrument_models.h"
#include "flightsim/instruments/panel.h"
#include "flightsim/instruments/warning_light.h"
#include "image_probe.h"
#include "snapshots.h"

namespace flightsim::instruments {
namespace {

std::filesystem::path aircraft(const char* name) { return std::filesystem::path(FLIGHTSIM_DATA_DIR) / "aircraft" / name; }

/// A climbing right turn at 95 kt, 3500 ft, engine at 2400 rpm.
fdm::rt::Snapshot cruise(double t) {
  auto s = test::snapshot_at(t);
  s.instruments.indicated_airspeed_mps = 95.0 * 1852.0 / 3600.0;
  s.instruments.static_pressure_Pa = 88650.0;   // about 3600 ft pressure altitude
  s.instruments.vertical_speed_mps = 2.5;
  s.instruments.turn_rate_rps = 0.05;
  s.instruments.slip_mps2 = 0.6;
  s.instruments.engine_rpm = 2400.0;
  s.instruments.rotor_rpm = 404.0;
  s.instruments.manifold_pressure_Pa = 22.0 * 3386.389;
  s.instruments.fuel_kg = 110.0;
  s.sample.pitch_deg = 4.0;
  s.sample.roll_deg = 18.0;
  s.sample.heading_deg = 65.0;
  s.surfaces.flaps = 1.0 / 3.0;
  s.surfaces.pitch_trim = 0.2;
  return s;
}

/// The panel's first gauge of type T (the gauges have no Q_OBJECT, so findChild cannot tell them apart).
template <class T>
T* gauge_of(const InstrumentPanel& panel) {
  for (Gauge* g : panel.gauges())
    if (auto* t = dynamic_cast<T*>(g)) return t;
  return nullptr;
}

void save(QWidget& w, int width, int height, const char* name) {
  const QImage img = test::render(w, width, height);
  QDir().mkpath(FLIGHTSIM_INSTRUMENTS_PNG_DIR);
  ASSERT_TRUE(img.save(QString(FLIGHTSIM_INSTRUMENTS_PNG_DIR) + "/" + name));
}

TEST(InstrumentPanel, BuildsEachAircraftsGauges) {
  auto c172 = InstrumentPanel::for_aircraft(aircraft("c172"));
  EXPECT_EQ(c172->gauges().size(), 9u);
  auto r44 = InstrumentPanel::for_aircraft(aircraft("r44"));
  EXPECT_EQ(r44->gauges().size(), 8u);
  auto brick = InstrumentPanel::for_aircraft(aircraft("nasa_brick"));  // no panel.xml: the default
  EXPECT_EQ(brick->gauges().size(), 5u);
}

TEST(InstrumentPanel, BadPanelFileThrowsFileError) {
  const auto dir = std::filesystem::path(FLIGHTSIM_INSTRUMENTS_PNG_DIR) / "bad_aircraft";
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "panel.xml") << "<panel name='x'>\n<instrument type='sonar' row='0' column='0'/></panel>"; }
  EXPECT_THROW(InstrumentPanel::for_aircraft(dir), fdm::FileError);
}

TEST(InstrumentPanel, AdvancesBySimulatedTimeAndResetsWhenTimeGoesBack) {
  auto panel = InstrumentPanel::for_aircraft(aircraft("c172"));
  auto s = test::snapshot_at(10.0);
  panel->show_snapshot(s);  // the first: settled at the snapshot's values
  EXPECT_EQ(panel->dynamics().indications().vertical_speed_mps, 0.0);
  s.instruments.vertical_speed_mps = 4.0;
  for (int i = 1; i <= 90; ++i) {  // 3 s at 30 Hz: one VSI time constant
    s.time_s = 10.0 + i / 30.0;
    panel->show_snapshot(s);
  }
  EXPECT_NEAR(panel->dynamics().indications().vertical_speed_mps, 4.0 * (1.0 - std::exp(-1.0)), 1e-6);
  const double before = panel->dynamics().indications().vertical_speed_mps;
  panel->show_snapshot(s);  // the same time again (paused): nothing moves
  EXPECT_EQ(panel->dynamics().indications().vertical_speed_mps, before);
  s.time_s = 2.0;  // a replay seeking back: settled at once
  panel->show_snapshot(s);
  EXPECT_EQ(panel->dynamics().indications().vertical_speed_mps, 4.0);
}

TEST(InstrumentPanel, KollsmanKnobChangesTheReading) {
  auto panel = InstrumentPanel::for_aircraft(aircraft("c172"));
  panel->show_snapshot(test::snapshot_at(0.0));
  EXPECT_NEAR(panel->dynamics().indications().altitude_m, 0.0, 1e-6);
  AltimeterGauge* alt = gauge_of<AltimeterGauge>(*panel);
  ASSERT_NE(alt, nullptr);
  alt->step_setting(+10);  // 29.92 -> 30.02 inHg (the window's 0.01 inHg steps, from 29.92)
  panel->show_snapshot(test::snapshot_at(0.1));
  EXPECT_NEAR(alt->setting_Pa() / 3386.389, 30.02, 1e-9);
  // 0.1 inHg up reads about 91 ft higher at sea level: H_p(p) - H_p(setting) (test_models.cpp
  // checks H_p against the closed form).
  const double expected = pressure_altitude_m(101325.0) - pressure_altitude_m(30.02 * 3386.389);
  EXPECT_NEAR(expected / 0.3048, 91.2, 0.1);
  EXPECT_NEAR(panel->dynamics().indications().altitude_m, expected, 1e-6);
}

TEST(InstrumentPanel, LowRotorRpmLightFollowsTheWarningBit) {
  auto panel = InstrumentPanel::for_aircraft(aircraft("r44"));
  WarningLight* light = gauge_of<WarningLight>(*panel);
  ASSERT_NE(light, nullptr);
  auto s = test::snapshot_at(0.0);
  panel->show_snapshot(s);
  EXPECT_FALSE(light->lit());
  s.time_s = 0.1;
  s.instruments.warnings = fdm::kWarningLowRotorRpm;
  panel->show_snapshot(s);
  EXPECT_TRUE(light->lit());
}

TEST(InstrumentPanel, RendersBothPanelsToPng) {
  for (const char* name : {"c172", "r44"}) {
    auto panel = InstrumentPanel::for_aircraft(aircraft(name));
    auto s = cruise(0.0);
    if (std::string(name) == "r44") s.instruments.warnings = fdm::kWarningLowRotorRpm;
    panel->show_snapshot(s);
    const int columns = panel->spec().columns;
    save(*panel, columns * 260, 2 * 260, (std::string("panel_") + name + ".png").c_str());
    save(*panel, columns * 110, 2 * 110, (std::string("panel_") + name + "_small.png").c_str());
  }
}

}  // namespace
}  // namespace flightsim::instruments
