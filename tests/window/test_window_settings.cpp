// The window's units switch (status bar and HUD, kept in the settings) and the R44 flown as a
// helicopter (known by its rotor: the lever keys move the collective).
#include <QAction>
#include <QDockWidget>
#include <QLabel>
#include <QListWidget>
#include <QSettings>
#include <QStatusBar>

#include "flightsim/window/scene_view.h"
#include "window_fixture.h"

namespace flightsim::test {
namespace {

QString air_text(window::MainWindow& w) { return w.findChild<QLabel*>("status_air")->text(); }

// The live plots' list entry for the first variable, "indicated airspeed [kt]".
QString first_plot_item(window::MainWindow& w) {
  auto* dock = w.findChild<QDockWidget*>("plots_dock");
  auto* list = dock ? dock->findChild<QListWidget*>() : nullptr;
  return list && list->count() > 0 ? list->item(0)->text() : QString();
}

TEST_F(WindowTest, TheUnitsSwitchChangesTheStatusBarAndHudAndIsKept) {
  window::MainWindow& w = open();
  ASSERT_TRUE(w.fly(window::final_approach("c172", "27")));
  EXPECT_EQ(w.units(), window::Units::Aviation);  // the default: what pilots read
  EXPECT_EQ(first_plot_item(w), "indicated airspeed [kt]");
  ASSERT_TRUE(wait_until([&] { return air_text(w).contains(" kt · ") && air_text(w).contains(" ft/min"); }, 3000))
      << air_text(w).toStdString();
  w.action("action_units_metric")->trigger();
  EXPECT_EQ(w.units(), window::Units::Metric);
  EXPECT_EQ(w.scene_view()->units(), window::Units::Metric);
  EXPECT_TRUE(w.action("action_units_metric")->isChecked());
  EXPECT_FALSE(w.action("action_units_aviation")->isChecked());
  EXPECT_EQ(first_plot_item(w), "indicated airspeed [km/h]");  // the live plots follow
  // On final at 90 KCAS: some 160-175 km/h indicated, about 300 m up.
  ASSERT_TRUE(wait_until([&] { return air_text(w).contains(" km/h · ") && air_text(w).contains(" m/s"); }, 3000))
      << air_text(w).toStdString();
  const double kmh = air_text(w).section(' ', 1, 1).toDouble();
  EXPECT_GT(kmh, 140.0);
  EXPECT_LT(kmh, 190.0);

  w.close();  // saves the settings
  EXPECT_EQ(QSettings().value("view/units").toString(), "metric");
  window_.reset();
  window::MainWindow& again = open();
  EXPECT_EQ(again.units(), window::Units::Metric);
  EXPECT_TRUE(again.action("action_units_metric")->isChecked());
  EXPECT_EQ(first_plot_item(again), "indicated airspeed [km/h]");
}

TEST_F(WindowTest, TheR44FliesAsAHelicopterItsLeverKeysMoveTheCollective) {
  window::MainWindow& w = open();
  window::FlightSetup r44;
  r44.aircraft = "r44";
  ASSERT_TRUE(w.fly(r44));
  EXPECT_TRUE(w.session()->rotorcraft());
  ASSERT_NE(w.session()->input(), nullptr);
  EXPECT_EQ(w.session()->input()->levers(), input::LeverKeys::Collective);
  ASSERT_TRUE(w.fly(window::FlightSetup{}));  // the C172
  EXPECT_FALSE(w.session()->rotorcraft());
  EXPECT_EQ(w.session()->input()->levers(), input::LeverKeys::Throttle);
}

}  // namespace
}  // namespace flightsim::test
