#include "panels.h"

#include <QDockWidget>
#include <QLabel>
#include <QMainWindow>

#ifdef FLIGHTSIM_HAVE_INSTRUMENTS
#include "flightsim/instruments/panel.h"
#include "flightsim/instruments/plot_dock.h"
#endif

namespace flightsim::window {

PanelHost::PanelHost(QMainWindow& window) : window_(window), panel_dock_(new QDockWidget("Instruments", &window)) {
  panel_dock_->setObjectName("instruments_dock");
  panel_dock_->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetClosable |
                           QDockWidget::DockWidgetFloatable);
  window.addDockWidget(Qt::BottomDockWidgetArea, panel_dock_);
#ifdef FLIGHTSIM_HAVE_INSTRUMENTS
  auto* plots = new instruments::PlotDock(&window);
  plots->setObjectName("plots_dock");
  plots->select("indicated airspeed");
  plots->select("pressure altitude");
  window.addDockWidget(Qt::RightDockWidgetArea, plots);
  plots->hide();  // View > Plots
  plot_dock_ = plots;
#endif
}

void PanelHost::set_aircraft(const std::filesystem::path& aircraft_dir) {
  error_.clear();
#ifdef FLIGHTSIM_HAVE_INSTRUMENTS
  try {
    auto panel = instruments::InstrumentPanel::for_aircraft(aircraft_dir, panel_dock_);
    panel_ = panel.release();  // owned by the dock from here
    panel_->setObjectName("instrument_panel");
  } catch (const std::exception& e) {
    error_ = QString::fromUtf8(e.what());
    panel_ = new QLabel("The instrument panel could not be built:\n" + error_, panel_dock_);
  }
#else
  (void)aircraft_dir;
  panel_ = new QLabel("This build has no instrument panel (gui/instruments).", panel_dock_);
#endif
  if (QWidget* old = panel_dock_->widget()) old->deleteLater();
  panel_dock_->setWidget(panel_);
}

void PanelHost::show(const fdm::rt::Snapshot& s, bool is_new) {
#ifdef FLIGHTSIM_HAVE_INSTRUMENTS
  if (auto* p = dynamic_cast<instruments::InstrumentPanel*>(panel_)) p->show_snapshot(s);
  if (is_new && plot_dock_ && plot_dock_->isVisible()) static_cast<instruments::PlotDock*>(plot_dock_)->add_snapshot(s);
#else
  (void)s;
  (void)is_new;
#endif
}

void PanelHost::clear_plots() {
#ifdef FLIGHTSIM_HAVE_INSTRUMENTS
  if (plot_dock_) static_cast<instruments::PlotDock*>(plot_dock_)->clear();
#endif
}

void PanelHost::set_units(Units u) {
#ifdef FLIGHTSIM_HAVE_INSTRUMENTS
  if (plot_dock_)
    static_cast<instruments::PlotDock*>(plot_dock_)
        ->set_units(u == Units::Metric ? instruments::PlotUnits::Metric : instruments::PlotUnits::Aviation);
#else
  (void)u;
#endif
}

}  // namespace flightsim::window
