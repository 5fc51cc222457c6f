#include "flightsim/instruments/altimeter_gauge.h"

#include <cmath>

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include "flightsim/instruments/gauge_painting.h"
#include "flightsim/instruments/instrument_models.h"

namespace flightsim::instruments {
namespace {
constexpr double kFt = 0.3048;
constexpr double kInHg = 3386.389;  // Pa, at 0 degC (fdm/src/units.cpp)
}  // namespace

AltimeterGauge::AltimeterGauge(InstrumentSpec spec, QWidget* parent) : Gauge(parent), spec_(std::move(spec)) {}

void AltimeterGauge::show_indications(const Indications& in) {
  show_value(altitude_ft_, in.altitude_m / kFt, 0.1);  // 0.04 deg of the 100 ft pointer
  show_value(setting_Pa_, in.setting_Pa, 0.5);
}

void AltimeterGauge::set_reading(double altitude_m, double setting_Pa) {
  altitude_ft_ = altitude_m / kFt;
  setting_Pa_ = setting_Pa;
  update();
}

void AltimeterGauge::step_setting(int clicks) {
  const double step = spec_.setting_in_hPa ? 100.0 : 0.01 * kInHg;
  // Snap to the window's resolution, so that repeated clicks read 29.93, 29.94 and not 29.9299.
  const double steps = std::round(setting_Pa_ / step) + clicks;
  setting_Pa_ = std::clamp(steps * step, Altimeter::kMinSetting_Pa, Altimeter::kMaxSetting_Pa);
  if (setting_changed_) setting_changed_(setting_Pa_);
  update();
}

void AltimeterGauge::wheelEvent(QWheelEvent* e) {
  const int clicks = e->angleDelta().y() / 120;
  if (clicks != 0) step_setting(clicks);
  e->accept();
}

void AltimeterGauge::mousePressEvent(QMouseEvent* e) {
  const QPointF f = face_transform().inverted().map(e->position());
  const QPointF d = f - knob_centre();
  if (std::hypot(d.x(), d.y()) > 16.0) return QWidget::mousePressEvent(e);
  step_setting(d.x() < 0.0 ? -1 : 1);
  e->accept();
}

QString AltimeterGauge::setting_text() const {
  if (spec_.setting_in_hPa) return QString::number(std::lround(setting_Pa_ / 100.0));
  return QString::number(setting_Pa_ / kInHg, 'f', 2);
}

void AltimeterGauge::draw_window(QPainter& p) const {
  const QRectF window(40, -9, 34, 18);
  p.setPen(QPen(QColor(90, 90, 90), 1.0));
  p.setBrush(QColor(235, 235, 225));
  p.drawRect(window);
  paint::text(p, window.center(), setting_text(), 11, QColor(20, 20, 20), true);
  paint::text(p, {57, 16}, spec_.setting_in_hPa ? "hPa" : "inHg", 7, paint::ink_color());
}

void AltimeterGauge::draw_static(QPainter& p) const {
  paint::face(p);
  DialScale dial;
  dial.min = 0.0; dial.max = 10.0; dial.sweep_deg = 360.0;
  dial.major = 1.0; dial.minor = 0.2; dial.label_every = 1.0; dial.label_unit = 1.0;
  paint::ticks(p, dial, 90, 66, 17);
  paint::text(p, {0, -36}, QString::fromStdString(spec_.title.empty() ? "ALT" : spec_.title), 10, paint::ink_color(), true);
  paint::text(p, {0, -24}, "100 FEET", 7, paint::ink_color());
  // The knob, at 7 o'clock on the case (clear of the window at 3 o'clock).
  p.setPen(QPen(QColor(20, 20, 20), 1.0));
  p.setBrush(QColor(70, 70, 74));
  p.drawEllipse(knob_centre(), 13, 13);
  for (int i = 0; i < 12; ++i) {
    p.setPen(QPen(QColor(120, 120, 125), 1.2));
    p.drawLine(knob_centre() + paint::polar(9, i * 30.0), knob_centre() + paint::polar(13, i * 30.0));
  }
}

void AltimeterGauge::draw(QPainter& p) const {
  draw_window(p);  // the pressure setting changes with the knob
  // 10 000 ft: a thin needle to the rim ending in a triangle; 1000 ft: short and wide; 100 ft: long.
  const double a10k = ten_thousands_deg(altitude_ft_);
  paint::needle(p, a10k, 88, 2.2, paint::ink_color());
  p.save();
  p.rotate(a10k);
  p.setPen(Qt::NoPen);
  p.setBrush(paint::ink_color());
  p.drawPolygon(QPolygonF({QPointF(0, -78), QPointF(-6, -90), QPointF(6, -90)}));
  p.restore();
  paint::needle(p, thousands_deg(altitude_ft_), 52, 10, paint::ink_color());
  paint::needle(p, hundreds_deg(altitude_ft_), 82, 6, paint::ink_color());
  paint::hub(p, 7);
}

}  // namespace flightsim::instruments
