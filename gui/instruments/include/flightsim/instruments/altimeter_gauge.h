#pragma once
// The three-pointer sensitive altimeter: 100 ft (long), 1000 ft (short, wide) and 10 000 ft
// (thin, with its triangle at the rim) pointers over a 0-9 dial, the Kollsman window at 3 o'clock
// and the setting knob at 7 o'clock: the mouse wheel over the gauge, or a click on the knob (left
// half down, right half up), steps the setting by 0.01 inHg or 1 hPa.
#include <functional>

#include "flightsim/instruments/gauge.h"

namespace flightsim::instruments {

class AltimeterGauge : public Gauge {
 public:
  AltimeterGauge(InstrumentSpec spec, QWidget* parent = nullptr);

  void show_indications(const Indications& in) override;
  /// Sets what the gauge shows directly (a test): altitude [m], setting [Pa].
  void set_reading(double altitude_m, double setting_Pa);
  /// Called with the new setting [Pa] when the pilot turns the knob (the panel's altimeter model).
  void on_setting_changed(std::function<void(double)> f) { setting_changed_ = std::move(f); }
  void step_setting(int clicks);
  double setting_Pa() const { return setting_Pa_; }
  bool setting_in_hPa() const { return spec_.setting_in_hPa; }

  /// Pointer angles, deg clockwise from 12 o'clock, for an altitude in feet.
  static double hundreds_deg(double ft) { return std::fmod(ft, 1000.0) / 1000.0 * 360.0; }
  static double thousands_deg(double ft) { return std::fmod(ft, 10000.0) / 10000.0 * 360.0; }
  static double ten_thousands_deg(double ft) { return std::fmod(ft, 100000.0) / 100000.0 * 360.0; }
  /// The knob's centre in face coordinates.
  static QPointF knob_centre() { return {-62, 62}; }

 protected:
  void draw_static(QPainter& p) const override;
  void draw(QPainter& p) const override;
  void wheelEvent(QWheelEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;

 private:
  void draw_window(QPainter& p) const;
  QString setting_text() const;

  InstrumentSpec spec_;
  double altitude_ft_ = 0.0;
  double setting_Pa_ = 101325.0;
  std::function<void(double)> setting_changed_;
};

}  // namespace flightsim::instruments
