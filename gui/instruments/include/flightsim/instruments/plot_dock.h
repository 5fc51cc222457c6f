#pragma once
// Live plots: a dock where the user ticks any published variable (plot_variables.h) and watches
// strip charts of the last minute of simulated time, one lane per variable. Fed with snapshots
// by the window (live or replay); time going backwards clears the history.
#include <string_view>

#include <QDockWidget>

class QListWidget;

#include "fdm/rt/snapshot.h"
#include "flightsim/instruments/plot_variables.h"

namespace flightsim::instruments {

class StripChart;

class PlotDock : public QDockWidget {
 public:
  explicit PlotDock(QWidget* parent = nullptr);

  void add_snapshot(const fdm::rt::Snapshot& snapshot);
  void clear();

  /// Ticks (or unticks) a variable by name (plot_variables.h); false if there is none of that name.
  bool select(std::string_view name, bool on = true);
  /// The units of the list and the charts (the window's View > Units).
  void set_units(PlotUnits units);
  /// The list's text for variable i: "indicated airspeed [kt]".
  QString item_text(std::size_t i) const;
  StripChart& chart() { return *chart_; }

 private:
  StripChart* chart_;  // owned by Qt
  QListWidget* list_;  // owned by Qt
};

}  // namespace flightsim::instruments
