#include "flightsim/instruments/gauge.h"

#include <algorithm>
#include <cmath>

#include <QPainter>

#include "flightsim/instruments/gauge_painting.h"

namespace flightsim::instruments {

Gauge::Gauge(QWidget* parent) : QWidget(parent) {
  QSizePolicy policy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  policy.setHeightForWidth(true);
  setSizePolicy(policy);
  // The gauge fills its whole rectangle (the corners in the panel's colour), so the panel beneath
  // need not be repainted with it.
  setAttribute(Qt::WA_OpaquePaintEvent, true);
}

QTransform Gauge::face_transform() const {
  const double side = std::min(width(), height());
  QTransform t;
  t.translate(width() / 2.0, height() / 2.0);
  t.scale(side / 200.0, side / 200.0);
  return t;
}

void Gauge::show_value(double& shown, double value, double tolerance) {
  if (std::abs(value - shown) <= tolerance) return;
  shown = value;
  update();
}

namespace {

void antialias(QPainter& p) {
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setRenderHint(QPainter::TextAntialiasing, true);
}

}  // namespace

void Gauge::cache_static() {
  const qreal ratio = devicePixelRatioF();
  const QSize pixels = (QSizeF(size()) * ratio).toSize();
  if (face_.size() == pixels && face_.devicePixelRatio() == ratio) return;
  face_ = QPixmap(pixels);
  face_.setDevicePixelRatio(ratio);
  face_.fill(palette().color(QPalette::Window));
  bezel_ = QPixmap(pixels);
  bezel_.setDevicePixelRatio(ratio);
  bezel_.fill(Qt::transparent);
  QPainter f(&face_);
  antialias(f);
  f.setTransform(face_transform());
  draw_static(f);
  QPainter b(&bezel_);
  antialias(b);
  b.setTransform(face_transform());
  paint::bezel(b);
}

void Gauge::paintEvent(QPaintEvent*) {
  cache_static();
  QPainter p(this);
  p.drawPixmap(0, 0, face_);
  antialias(p);
  p.setTransform(face_transform());
  p.save();
  draw(p);
  p.restore();
  p.resetTransform();
  p.drawPixmap(0, 0, bezel_);
}

}  // namespace flightsim::instruments
