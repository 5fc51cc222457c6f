#include "flightsim/instruments/dial_gauge.h"

#include <QPainter>

#include "flightsim/instruments/gauge_painting.h"

namespace flightsim::instruments {

DialGauge::DialGauge(InstrumentSpec spec, std::vector<Needle> needles, QWidget* parent)
    : Gauge(parent), spec_(std::move(spec)), needles_(std::move(needles)), values_(needles_.size(), spec_.scale.min) {}

void DialGauge::show_indications(const Indications& in) {
  // A ten-thousandth of the scale: a few hundredths of a degree of needle.
  const double tolerance = 1e-4 * (spec_.scale.max - spec_.scale.min);
  for (std::size_t i = 0; i < needles_.size(); ++i) show_value(values_[i], needles_[i].read(spec_, in), tolerance);
}

void DialGauge::set_values(const std::vector<double>& values) {
  for (std::size_t i = 0; i < values_.size() && i < values.size(); ++i) values_[i] = values[i];
  update();
}

void DialGauge::draw_static(QPainter& p) const {
  paint::face(p);
  const DialScale& s = spec_.scale;
  paint::arcs(p, s, 82, 90);
  paint::ticks(p, s, 90, 64, 15);
  paint::text(p, {0, -34}, QString::fromStdString(spec_.title), 10, paint::ink_color(), true);
  paint::text(p, {0, 34}, QString::fromStdString(s.unit_text), 9, paint::ink_color());
}

void DialGauge::draw(QPainter& p) const {
  for (std::size_t i = 0; i < needles_.size(); ++i) {
    const Needle& n = needles_[i];
    const double a = needle_angle_deg(i);
    paint::needle(p, a, n.length, n.width, paint::ink_color());
    if (!n.label.isEmpty()) {
      // The letter on a tag near the needle's tip, upright, so the two needles can be told apart.
      const QPointF tag = paint::polar(n.length * 0.62, a);
      p.setPen(QPen(paint::ink_color(), 1.5));
      p.setBrush(paint::face_color());
      p.drawEllipse(tag, 7.5, 7.5);
      paint::text(p, tag, n.label, 10, paint::ink_color(), true);
    }
  }
  paint::hub(p, 8);
}

}  // namespace flightsim::instruments
