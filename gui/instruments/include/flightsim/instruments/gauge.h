#pragma once
// The base of every instrument widget: a square face drawn with QPainter in face coordinates
// (radius 100 around the centre, y down, angles clockwise from 12 o'clock), scaled to the widget,
// so it is crisp at any size and needs no OpenGL.
#include <QPixmap>
#include <QWidget>

#include "flightsim/instruments/panel_dynamics.h"

class QPainter;

namespace flightsim::instruments {

class Gauge : public QWidget {
 public:
  explicit Gauge(QWidget* parent = nullptr);

  /// Takes what the instrument shows from the panel's indications and schedules a repaint.
  virtual void show_indications(const Indications& in) = 0;

  QSize sizeHint() const override { return {240, 240}; }
  QSize minimumSizeHint() const override { return {80, 80}; }
  bool hasHeightForWidth() const override { return true; }
  int heightForWidth(int w) const override { return w; }

  /// Face coordinates to widget pixels (the largest centred square).
  QTransform face_transform() const;

  /// Sets `shown` to `value` and schedules a repaint if it moved by more than `tolerance`: at
  /// display rate most gauges stand still, and a still gauge costs nothing.
  void show_value(double& shown, double value, double tolerance);

 protected:
  void paintEvent(QPaintEvent*) override;
  /// Draws what does not move (the face, its scale and printing) in face coordinates. It is
  /// drawn once per widget size into a pixmap that each repaint copies: text and tick marks are
  /// most of a gauge's painting, and at display rate only its needles move.
  virtual void draw_static(QPainter&) const {}
  /// Draws what moves, over the static face (the bezel is drawn after it, on top).
  virtual void draw(QPainter& p) const = 0;

 private:
  /// The pixmaps of the static face and of the bezel, at the widget's size and pixel ratio.
  void cache_static();
  QPixmap face_, bezel_;
};

}  // namespace flightsim::instruments
