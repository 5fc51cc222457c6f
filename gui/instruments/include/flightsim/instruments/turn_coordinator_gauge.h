#pragma once
// The turn coordinator: the miniature aircraft banks with the rate gyro's reading, reaching the
// L and R marks at a standard-rate turn (3 deg/s, two minutes for 360); the ball in its tube below.
#include "flightsim/instruments/gauge.h"

namespace flightsim::instruments {

class TurnCoordinatorGauge : public Gauge {
 public:
  explicit TurnCoordinatorGauge(InstrumentSpec spec, QWidget* parent = nullptr);
  void show_indications(const Indications& in) override;
  void set_reading(double turn_rate_rps, double ball_rad);

  static constexpr double kStandardRate_dps = 3.0;
  static constexpr double kMarkBank_deg = 20.0;  // the symbol's bank at the standard-rate marks
  static constexpr double kMaxBank_deg = 40.0;   // its stop

 protected:
  void draw_static(QPainter& p) const override;
  void draw(QPainter& p) const override;

 private:
  void draw_ball(QPainter& p) const;
  InstrumentSpec spec_;
  double turn_dps_ = 0.0, ball_deg_ = 0.0;
};

}  // namespace flightsim::instruments
