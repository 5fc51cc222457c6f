#include "flightsim/instruments/turn_coordinator_gauge.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <QPainter>
#include <QPainterPath>

#include "flightsim/instruments/gauge_painting.h"

namespace flightsim::instruments {
namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kTubeRadius = 150.0;  // the tube's curvature, face units: the ball rides on this circle
constexpr double kTubeCentreY = -95.0;
}  // namespace

TurnCoordinatorGauge::TurnCoordinatorGauge(InstrumentSpec spec, QWidget* parent) : Gauge(parent), spec_(std::move(spec)) {}

void TurnCoordinatorGauge::show_indications(const Indications& in) {
  show_value(turn_dps_, in.turn_rate_rps * kDeg, 0.005);
  show_value(ball_deg_, in.ball_rad * kDeg, 0.01);
}

void TurnCoordinatorGauge::set_reading(double turn_rate_rps, double ball_rad) {
  turn_dps_ = turn_rate_rps * kDeg;
  ball_deg_ = ball_rad * kDeg;
  update();
}

void TurnCoordinatorGauge::draw_ball(QPainter& p) const {
  // The glass tube: an arc of the circle of kTubeRadius, sagging at the bottom of the face.
  QPainterPath tube;
  const QRectF outer(-kTubeRadius - 7, kTubeCentreY - kTubeRadius - 7, 2 * kTubeRadius + 14, 2 * kTubeRadius + 14);
  const QRectF inner(-kTubeRadius + 7, kTubeCentreY - kTubeRadius + 7, 2 * kTubeRadius - 14, 2 * kTubeRadius - 14);
  tube.arcMoveTo(outer, -90 - 16);
  tube.arcTo(outer, -90 - 16, 32);
  tube.arcTo(inner, -90 + 16, -32);
  tube.closeSubpath();
  p.setPen(QPen(QColor(90, 90, 90), 1.0));
  p.setBrush(QColor(225, 225, 210));
  p.drawPath(tube);
  // The reference wires either side of the centre, one ball wide.
  p.setPen(QPen(QColor(30, 30, 30), 1.6));
  for (double a : {-3.1, 3.1}) {
    const double r = a * std::numbers::pi / 180.0;
    const QPointF c(kTubeRadius * std::sin(r), kTubeCentreY + kTubeRadius * std::cos(r));
    p.drawLine(c + QPointF(0, -8), c + QPointF(0, 8));
  }
  const double b = std::clamp(ball_deg_, -14.0, 14.0) * 150.0 / kTubeRadius * std::numbers::pi / 180.0;
  const QPointF ball(kTubeRadius * std::sin(b), kTubeCentreY + kTubeRadius * std::cos(b));
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(15, 15, 15));
  p.drawEllipse(ball, 6.2, 6.2);
}

void TurnCoordinatorGauge::draw_static(QPainter& p) const {
  paint::face(p);
  // Level and standard-rate marks (L, R).
  p.setPen(QPen(paint::ink_color(), 3.0, Qt::SolidLine, Qt::FlatCap));
  for (double a : {-90.0, 90.0, -90.0 + kMarkBank_deg, 90.0 + kMarkBank_deg}) p.drawLine(paint::polar(70, a), paint::polar(84, a));
  paint::text(p, paint::polar(60, -90.0 + kMarkBank_deg + 8), "L", 12, paint::ink_color(), true);
  paint::text(p, paint::polar(60, 90.0 + kMarkBank_deg - 8), "R", 12, paint::ink_color(), true);
  paint::text(p, {0, -58}, QString::fromStdString(spec_.title.empty() ? "TURN COORDINATOR" : spec_.title), 8,
              paint::ink_color(), true);
  paint::text(p, {0, 36}, "2 MIN.", 9, paint::ink_color(), true);
  paint::text(p, {0, 78}, "NO PITCH INFORMATION", 5.5, paint::ink_color());
}

void TurnCoordinatorGauge::draw(QPainter& p) const {
  draw_ball(p);
  // The aircraft seen from behind, banked by the gyro's reading.
  const double bank = std::clamp(turn_dps_ / kStandardRate_dps * kMarkBank_deg, -kMaxBank_deg, kMaxBank_deg);
  p.save();
  p.rotate(bank);
  p.setPen(Qt::NoPen);
  p.setBrush(paint::ink_color());
  p.drawRoundedRect(QRectF(-74, -3, 148, 6), 3, 3);
  p.drawEllipse(QPointF(0, 0), 10, 10);
  p.drawRect(QRectF(-2, -20, 4, 12));
  p.drawRoundedRect(QRectF(-18, -19, 36, 4), 2, 2);
  p.restore();
}

}  // namespace flightsim::instruments
