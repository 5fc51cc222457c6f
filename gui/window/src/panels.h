#pragma once
// The instrument panel and the live plots (gui/instruments), in docks of the main window. Built
// without gui/instruments the panel dock says so and the plots are absent.
#include <filesystem>

#include <QString>

#include "fdm/rt/snapshot.h"
#include "flightsim/window/units.h"

class QDockWidget;
class QMainWindow;
class QWidget;

namespace flightsim::window {

class PanelHost {
 public:
  explicit PanelHost(QMainWindow& window);

  /// The panel of this aircraft (its folder); a bad panel.xml is shown as the error in the dock.
  void set_aircraft(const std::filesystem::path& aircraft_dir);
  /// At display rate: the panel always, the plots when the snapshot is new.
  void show(const fdm::rt::Snapshot& s, bool is_new);
  void clear_plots();
  /// The plots' axes in the window's units (View > Units).
  void set_units(Units u);

  QDockWidget* panel_dock() const { return panel_dock_; }
  QDockWidget* plot_dock() const { return plot_dock_; }  // null without gui/instruments
  QWidget* panel() const { return panel_; }
  const QString& error() const { return error_; }

 private:
  QMainWindow& window_;
  QDockWidget* panel_dock_;
  QDockWidget* plot_dock_ = nullptr;
  QWidget* panel_ = nullptr;
  QString error_;
};

}  // namespace flightsim::window
