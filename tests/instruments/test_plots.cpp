// Live plots: the variable registry reads the snapshot (speeds and heights in SI, shown in the
// window's units); the history keeps the last minute and clears when time goes back; the dock
// plots the ticked variables, its axes in the chosen units.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "flightsim/instruments/plot_dock.h"
#include "flightsim/instruments/plot_history.h"
#include "flightsim/instruments/plot_variables.h"
#include "flightsim/instruments/strip_chart.h"
#include "image_probe.h"
#include "snapshots.h"

namespace flightsim::instruments {
namespace {

// The value a variable shows for snapshot s in the given units.
double shown(std::string_view name, const fdm::rt::Snapshot& s, PlotUnits u) {
  const PlotVariable& v = *find_plot_variable(name);
  return v.read(s) * display_unit(v, u).per_read_unit;
}

TEST(PlotVariables, NamesAreUniqueAndShowInTheirUnits) {
  std::set<std::string_view> names;
  for (const auto& v : plot_variables()) EXPECT_TRUE(names.insert(v.name).second) << v.name;
  auto s = test::snapshot_at(0.0);
  s.instruments.indicated_airspeed_mps = 51.444444444444444;  // 100 kt: 1 kt = 1852/3600 m/s exactly
  s.instruments.vertical_speed_mps = 5.08;                    // 1000 ft/min: 1 ft = 0.3048 m exactly
  s.instruments.pressure_altitude_m = 304.8;                  // 1000 ft
  s.instruments.manifold_pressure_Pa = 3386.389 * 24.0;
  s.telemetry.lateness_p99_ns = 2'500'000;
  s.sample.alpha_deg = 4.0;
  // Tolerances: a few ulps of the products (the definitions are exact).
  EXPECT_NEAR(shown("indicated airspeed", s, PlotUnits::Aviation), 100.0, 1e-9);
  EXPECT_NEAR(shown("indicated airspeed", s, PlotUnits::Metric), 185.2, 1e-9);
  EXPECT_NEAR(shown("vertical speed", s, PlotUnits::Aviation), 1000.0, 1e-9);
  EXPECT_NEAR(shown("vertical speed", s, PlotUnits::Metric), 5.08, 1e-12);
  EXPECT_NEAR(shown("pressure altitude", s, PlotUnits::Aviation), 1000.0, 1e-9);
  EXPECT_NEAR(shown("pressure altitude", s, PlotUnits::Metric), 304.8, 1e-12);
  // Quantities with one unit keep it whatever the window's units.
  for (PlotUnits u : {PlotUnits::Aviation, PlotUnits::Metric}) {
    EXPECT_NEAR(shown("manifold pressure", s, u), 24.0, 1e-12);
    EXPECT_NEAR(shown("lateness p99", s, u), 2.5, 1e-12);
    EXPECT_EQ(shown("alpha", s, u), 4.0);
    EXPECT_EQ(display_unit(*find_plot_variable("alpha"), u).symbol, "deg");
  }
  EXPECT_EQ(find_plot_variable("no such thing"), nullptr);
}

TEST(PlotVariables, EverySpeedHeightAndClimbFollowsTheUnits) {
  for (const auto& v : plot_variables()) {
    const std::string_view a = display_unit(v, PlotUnits::Aviation).symbol, m = display_unit(v, PlotUnits::Metric).symbol;
    if (v.quantity == Quantity::Other) {
      EXPECT_EQ(a, m) << v.name;
      EXPECT_NE(a, "m/s") << v.name << " is a speed or climb rate that does not follow the units";
      EXPECT_NE(a, "m") << v.name << " is a height that does not follow the units";
    } else {
      EXPECT_NE(a, m) << v.name;
    }
  }
  EXPECT_EQ(display_unit(*find_plot_variable("ground speed"), PlotUnits::Aviation).symbol, "kt");
  EXPECT_EQ(display_unit(*find_plot_variable("geodetic altitude"), PlotUnits::Metric).symbol, "m");
  EXPECT_EQ(display_unit(*find_plot_variable("vertical speed"), PlotUnits::Metric).symbol, "m/s");
}

// A climb from 80 to 110 kt over 30 s (and 1000 ft/min), at 60 Hz.
void fly_climb(PlotHistory& h) {
  for (int i = 0; i <= 1800; ++i) {
    auto s = test::snapshot_at(i / 60.0);
    s.instruments.indicated_airspeed_mps = (80.0 + i / 60.0) * 1852.0 / 3600.0;
    s.instruments.vertical_speed_mps = 5.08;
    h.add(s);
  }
}

TEST(StripChart, AxisIsInTheChosenUnits) {
  PlotHistory h;
  fly_climb(h);
  const auto ias = std::size_t(find_plot_variable("indicated airspeed") - plot_variables().data());
  const LaneAxis kt = lane_axis(h, ias, PlotUnits::Aviation), kmh = lane_axis(h, ias, PlotUnits::Metric);
  EXPECT_EQ(kt.unit.symbol, "kt");
  EXPECT_EQ(kmh.unit.symbol, "km/h");
  // The samples' range, padded by 8 % of it on each side (2.4 kt): 77.6 to 112.4 kt.
  EXPECT_NEAR(kt.lo, 80.0 - 2.4, 1e-9);
  EXPECT_NEAR(kt.hi, 110.0 + 2.4, 1e-9);
  // The same range in km/h (1 kt = 1.852 km/h), with a grid step of its own: the 1-2-5 step
  // at or above a third of the span, 20 kt for 34.8 kt, 50 km/h for 64.4 km/h.
  EXPECT_NEAR(kmh.lo, kt.lo * 1.852, 1e-9);
  EXPECT_NEAR(kmh.hi, kt.hi * 1.852, 1e-9);
  EXPECT_EQ(kt.step, 20.0);
  EXPECT_EQ(kmh.step, 50.0);
  PlotHistory empty;
  const LaneAxis none = lane_axis(empty, ias, PlotUnits::Metric);
  EXPECT_FALSE(none.lo <= none.hi);
  EXPECT_EQ(none.unit.symbol, "km/h");
}

TEST(PlotHistory, KeepsTheLastMinuteAndClearsWhenTimeGoesBack) {
  PlotHistory h;
  for (int i = 0; i <= 90 * 60; ++i) h.add(test::snapshot_at(i / 60.0));  // 90 s at 60 Hz
  EXPECT_NEAR(h.latest_time(), 90.0, 1e-9);
  EXPECT_GE(h.time(0), 90.0 - PlotHistory::kWindow_s - 1e-9);
  EXPECT_NEAR(h.time(0), 30.0, 1.0 / 60.0 + 1e-9);
  h.add(test::snapshot_at(5.0));  // a replay seeking back
  EXPECT_EQ(h.size(), 1u);
  h.add(test::snapshot_at(5.001));  // closer than kMinInterval_s: not kept
  EXPECT_EQ(h.size(), 1u);
}

TEST(PlotDock, PlotsTheTickedVariables) {
  PlotDock dock;
  EXPECT_TRUE(dock.select("indicated airspeed"));
  EXPECT_TRUE(dock.select("pitch"));
  EXPECT_FALSE(dock.select("warp factor"));
  ASSERT_EQ(dock.chart().selected().size(), 2u);
  for (int i = 0; i < 1800; ++i) {  // 30 s at 60 Hz: a climb and a pitch oscillation
    auto s = test::snapshot_at(i / 60.0);
    s.instruments.indicated_airspeed_mps = 40.0 + i * 0.005;
    s.sample.pitch_deg = 5.0 * std::sin(i / 60.0);
    dock.add_snapshot(s);
  }
  const QImage img = test::render(dock.chart(), 600, 400);
  // The first lane's trace colour (light blue) must be drawn: not a blank chart.
  int trace = 0;
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 600; ++x) {
      const QRgb c = img.pixel(x, y);
      trace += qBlue(c) > 200 && qGreen(c) > 150 && qRed(c) < 140;
    }
  EXPECT_GT(trace, 200);
  img.save(QString(FLIGHTSIM_INSTRUMENTS_PNG_DIR) + "/plots.png");
  // The unit along the first lane's axis, in the lane's colour, left of the tick labels.
  int unit_label = 0;
  for (int y = 20; y < 190; ++y)
    for (int x = 0; x < 14; ++x) {
      const QRgb c = img.pixel(x, y);
      unit_label += qBlue(c) > 150 && qGreen(c) > 110 && qRed(c) < 140;
    }
  EXPECT_GT(unit_label, 15) << "no unit drawn along the axis";
  dock.clear();
  EXPECT_EQ(dock.chart().history().size(), 0u);
}

TEST(PlotDock, FollowsTheUnits) {
  PlotDock dock;
  dock.select("indicated airspeed");
  dock.select("vertical speed");
  PlotHistory& h = dock.chart().history();
  fly_climb(h);
  const auto ias = std::size_t(find_plot_variable("indicated airspeed") - plot_variables().data());
  EXPECT_EQ(dock.item_text(ias), "indicated airspeed [kt]");
  (void)test::render(dock.chart(), 600, 400);  // the first show lays out the dock's splitter, resizing the chart
  const QImage aviation = test::render(dock.chart(), 600, 400);
  dock.set_units(PlotUnits::Metric);
  EXPECT_EQ(dock.chart().units(), PlotUnits::Metric);
  EXPECT_EQ(dock.item_text(ias), "indicated airspeed [km/h]");
  EXPECT_EQ(dock.chart().selected().size(), 2u) << "relabelling the list changed the selection";
  const QImage metric = test::render(dock.chart(), 600, 400);
  aviation.save(QString(FLIGHTSIM_INSTRUMENTS_PNG_DIR) + "/plots_aviation.png");
  metric.save(QString(FLIGHTSIM_INSTRUMENTS_PNG_DIR) + "/plots_metric.png");
  // The axis column (unit and tick labels) changes; the first lane's trace (light blue inside its
  // plot, y 20-190), scaled to its own range, does not move: a linear change of unit leaves
  // (v - lo) / (hi - lo) as it was, up to rounding at a pixel's edge (a few pixels allowed).
  const auto blue = [](QRgb c) { return qBlue(c) > 200 && qGreen(c) > 150 && qRed(c) < 140; };
  int axis_changed = 0, trace = 0, trace_moved = 0;
  for (int y = 20; y < 386; ++y)
    for (int x = 0; x < 60; ++x) axis_changed += aviation.pixel(x, y) != metric.pixel(x, y);
  for (int y = 20; y < 190; ++y)
    for (int x = 64; x < 594; ++x) {
      trace += blue(aviation.pixel(x, y));
      trace_moved += blue(aviation.pixel(x, y)) != blue(metric.pixel(x, y));
    }
  EXPECT_GT(axis_changed, 100);
  EXPECT_GT(trace, 200);
  EXPECT_LT(trace_moved, trace / 50) << "the traces moved with the units";
}

}  // namespace
}  // namespace flightsim::instruments
