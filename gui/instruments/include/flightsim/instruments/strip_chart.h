#pragma once
// Strip charts of the last minute, one lane per selected variable, each scaled to its own range,
// with its name, unit and latest value; the vertical axis is labelled with the unit, which follows
// the window's units (plot_variables.h). Drawn with QPainter, at most two points per pixel column
// (the minimum and maximum of the samples there), so it stays cheap at 60 Hz.
#include <vector>

#include <QWidget>

#include "flightsim/instruments/plot_history.h"
#include "flightsim/instruments/plot_variables.h"

namespace flightsim::instruments {

/// A lane's vertical axis in display units: the range of the samples in the window, padded, its
/// grid step (1, 2 or 5 times a power of ten), and the unit. `lo > hi` when there is no sample.
struct LaneAxis {
  double lo, hi, step;
  DisplayUnit unit;
};
LaneAxis lane_axis(const PlotHistory& history, std::size_t variable, PlotUnits units);

class StripChart : public QWidget {
 public:
  explicit StripChart(QWidget* parent = nullptr);

  PlotHistory& history() { return history_; }
  const PlotHistory& history() const { return history_; }
  void set_selected(std::vector<std::size_t> variables);
  const std::vector<std::size_t>& selected() const { return selected_; }
  void set_units(PlotUnits units);
  PlotUnits units() const { return units_; }
  QSize sizeHint() const override { return {420, 360}; }

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  void draw_lane(class QPainter& p, QRectF lane, std::size_t variable, const QColor& color) const;
  PlotHistory history_;
  std::vector<std::size_t> selected_;
  PlotUnits units_ = PlotUnits::Aviation;
};

}  // namespace flightsim::instruments
