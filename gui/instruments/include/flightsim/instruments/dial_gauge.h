#pragma once
// A round dial with one or two needles over a DialScale: the airspeed indicator, the vertical
// speed indicator, the tachometer, the manifold pressure gauge and the R44's dual tachometer.
#include <vector>

#include <QString>

#include "flightsim/instruments/gauge.h"

namespace flightsim::instruments {

class DialGauge : public Gauge {
 public:
  struct Needle {
    double (*read)(const InstrumentSpec&, const Indications&);  // the value on the scale, SI
    QString label;     // printed near the tip ("E", "R"), may be empty
    double length = 84.0;
    double width = 6.0;
  };
  DialGauge(InstrumentSpec spec, std::vector<Needle> needles, QWidget* parent = nullptr);

  void show_indications(const Indications& in) override;
  /// The needles' values (SI), e.g. for a test; schedules a repaint.
  void set_values(const std::vector<double>& values);
  /// Where needle i points, deg clockwise from 12 o'clock.
  double needle_angle_deg(std::size_t i) const { return spec_.scale.angle_deg(values_.at(i)); }

 protected:
  void draw_static(QPainter& p) const override;
  void draw(QPainter& p) const override;

 private:
  InstrumentSpec spec_;
  std::vector<Needle> needles_;
  std::vector<double> values_;
};

}  // namespace flightsim::instruments
