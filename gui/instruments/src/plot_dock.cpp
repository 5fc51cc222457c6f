#include "flightsim/instruments/plot_dock.h"

#include <QListWidget>
#include <QSignalBlocker>
#include <QSplitter>

#include "flightsim/instruments/plot_variables.h"
#include "flightsim/instruments/strip_chart.h"

namespace flightsim::instruments {

PlotDock::PlotDock(QWidget* parent) : QDockWidget("Live plots", parent) {
  setObjectName("live_plots");  // for QMainWindow::saveState
  auto* split = new QSplitter(Qt::Horizontal, this);
  list_ = new QListWidget(split);
  chart_ = new StripChart(split);
  for (std::size_t i = 0; i < plot_variables().size(); ++i) {
    auto* item = new QListWidgetItem(list_);
    item->setText(item_text(i));
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(Qt::Unchecked);
  }
  split->setStretchFactor(1, 3);
  setWidget(split);
  QObject::connect(list_, &QListWidget::itemChanged, this, [this](QListWidgetItem*) {
    std::vector<std::size_t> on;
    for (int i = 0; i < list_->count(); ++i)
      if (list_->item(i)->checkState() == Qt::Checked) on.push_back(std::size_t(i));
    chart_->set_selected(std::move(on));
  });
}

QString PlotDock::item_text(std::size_t i) const {
  const PlotVariable& v = plot_variables()[i];
  const std::string_view unit = display_unit(v, chart_->units()).symbol;
  return QString::fromUtf8(v.name.data(), qsizetype(v.name.size())) + " [" +
         QString::fromUtf8(unit.data(), qsizetype(unit.size())) + "]";
}

void PlotDock::set_units(PlotUnits units) {
  chart_->set_units(units);
  const QSignalBlocker quiet(list_);  // a new text is not a new choice of variables
  for (int i = 0; i < list_->count(); ++i) list_->item(i)->setText(item_text(std::size_t(i)));
}

void PlotDock::add_snapshot(const fdm::rt::Snapshot& snapshot) {
  chart_->history().add(snapshot);
  if (isVisible() && !chart_->selected().empty()) chart_->update();
}

void PlotDock::clear() {
  chart_->history().clear();
  chart_->update();
}

bool PlotDock::select(std::string_view name, bool on) {
  const auto vars = plot_variables();
  for (std::size_t i = 0; i < vars.size(); ++i)
    if (vars[i].name == name) {
      list_->item(int(i))->setCheckState(on ? Qt::Checked : Qt::Unchecked);
      return true;
    }
  return false;
}

}  // namespace flightsim::instruments
