#include "flightsim/instruments/strip_chart.h"

#include <algorithm>
#include <cmath>

#include <QPainter>

#include "flightsim/instruments/plot_variables.h"

namespace flightsim::instruments {
namespace {

const QColor kColors[] = {{80, 200, 255}, {255, 170, 60}, {120, 230, 120}, {240, 110, 200}, {230, 230, 90}};

/// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `n` steps over `span`.
double nice_step(double span, int n) {
  const double raw = span / n, p10 = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (raw <= m * p10) return m * p10;
  return 10.0 * p10;
}

QString qstr(std::string_view s) { return QString::fromUtf8(s.data(), qsizetype(s.size())); }

constexpr double kAxisWidth = 62;  // the unit, turned along the axis, and the tick labels

}  // namespace

LaneAxis lane_axis(const PlotHistory& history, std::size_t variable, PlotUnits units) {
  const DisplayUnit unit = display_unit(plot_variables()[variable], units);
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < history.size(); ++i) {
    const double v = history.value(i, variable) * unit.per_read_unit;
    if (std::isfinite(v)) { lo = std::min(lo, v); hi = std::max(hi, v); }
  }
  if (!(lo <= hi)) return {INFINITY, -INFINITY, 1.0, unit};
  const double pad = std::max((hi - lo) * 0.08, std::max(std::abs(hi), 1.0) * 1e-3);
  lo -= pad; hi += pad;
  return {lo, hi, nice_step(hi - lo, 3), unit};
}

StripChart::StripChart(QWidget* parent) : QWidget(parent) { setMinimumSize(240, 120); }

void StripChart::set_selected(std::vector<std::size_t> variables) {
  selected_ = std::move(variables);
  update();
}

void StripChart::set_units(PlotUnits units) {
  units_ = units;
  update();
}

void StripChart::draw_lane(QPainter& p, QRectF lane, std::size_t variable, const QColor& color) const {
  const PlotVariable& var = plot_variables()[variable];
  const double t1 = history_.latest_time(), t0 = t1 - PlotHistory::kWindow_s;
  const QRectF plot = lane.adjusted(kAxisWidth, 18, -6, -4);  // room for the name and value above
  p.setPen(QColor(70, 70, 74));
  p.setBrush(QColor(22, 22, 24));
  p.drawRect(plot);
  const std::size_t n = history_.size();
  const LaneAxis axis = lane_axis(history_, variable, units_);
  const double k = axis.unit.per_read_unit;
  const QString latest = n ? QString::number(history_.value(n - 1, variable) * k, 'g', 5) : QString("-");
  p.setPen(color);
  p.drawText(lane.adjusted(4, 0, 0, 0).topLeft() + QPointF(0, 13),
             qstr(var.name) + " [" + qstr(axis.unit.symbol) + "]  " + latest);
  // The axis's unit, read bottom to top beside the tick labels.
  p.save();
  p.translate(lane.left() + 12, plot.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-plot.height() / 2, -11, plot.height(), 13), Qt::AlignCenter, qstr(axis.unit.symbol));
  p.restore();
  if (!(axis.lo <= axis.hi)) return;
  const double lo = axis.lo, hi = axis.hi;
  const auto y_of = [&](double v) { return plot.bottom() - (v - lo) / (hi - lo) * plot.height(); };
  p.setPen(QColor(55, 55, 60));
  for (double g = std::ceil(lo / axis.step) * axis.step; g <= hi; g += axis.step) {
    p.drawLine(QPointF(plot.left(), y_of(g)), QPointF(plot.right(), y_of(g)));
    p.setPen(QColor(160, 160, 160));
    p.drawText(QRectF(lane.left() + 14, y_of(g) - 7, kAxisWidth - 18, 14), Qt::AlignRight | Qt::AlignVCenter,
               QString::number(g, 'g', 4));
    p.setPen(QColor(55, 55, 60));
  }
  // Min-max per pixel column: the trace keeps its peaks however many samples share a column.
  const int columns = std::max(1, int(plot.width()));
  QPolygonF trace;
  int col = -1;
  double cmin = 0, cmax = 0;
  const auto flush = [&] {
    if (col < 0) return;
    const double x = plot.left() + col;
    trace << QPointF(x, y_of(cmin)) << QPointF(x, y_of(cmax));
  };
  for (std::size_t i = 0; i < n; ++i) {
    const double t = history_.time(i), v = history_.value(i, variable) * k;
    if (t < t0 || !std::isfinite(v)) continue;
    const int c = std::clamp(int((t - t0) / PlotHistory::kWindow_s * columns), 0, columns - 1);
    if (c != col) { flush(); col = c; cmin = cmax = v; }
    cmin = std::min(cmin, v); cmax = std::max(cmax, v);
  }
  flush();
  // A cosmetic, aliased pen: the trace's many short vertical strokes are the chart's whole cost
  // otherwise (antialiased wide strokes go through the stroker).
  p.setRenderHint(QPainter::Antialiasing, false);
  p.setPen(QPen(color, 0));
  p.drawPolyline(trace);
}

void StripChart::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(34, 34, 36));
  if (selected_.empty()) {
    p.setPen(QColor(170, 170, 170));
    p.drawText(rect(), Qt::AlignCenter, "Tick variables in the list to plot the last minute");
    return;
  }
  const double h = double(height() - 14) / selected_.size();  // the time axis below the lanes
  for (std::size_t i = 0; i < selected_.size(); ++i)
    draw_lane(p, QRectF(0, i * h, width(), h), selected_[i], kColors[i % std::size(kColors)]);
  // The time axis, shared by the lanes: seconds before the latest sample, every 10 s.
  const QRectF plot(kAxisWidth, 0, width() - kAxisWidth - 6, height());
  p.setPen(QColor(150, 150, 150));
  for (int ago = 0; ago <= int(PlotHistory::kWindow_s); ago += 10) {
    const double x = plot.right() - ago / PlotHistory::kWindow_s * plot.width();
    p.drawText(QRectF(x - 20, height() - 14, 40, 14), Qt::AlignCenter, ago == 0 ? QString("0 s") : QString::number(-ago));
  }
}

}  // namespace flightsim::instruments
