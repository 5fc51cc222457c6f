#pragma once
// The 3-D view: an embedded osgViewer that draws the Scene (gui/scene) for the latest snapshot,
// with an optional head-up display painted over it, in a QOpenGLWindow (a native child window in
// QWidget::createWindowContainer). Not a QOpenGLWidget: under llvmpipe, composing a
// QOpenGLWidget's window costs 17-20 ms of CPU per frame (docs/performance.md, "The window's
// composition"); a native window swaps its own pixels. Qt owns the GL context and the thread
// (SingleThreaded viewer; platform notes section 4). The mouse turns the head in the cockpit and
// moves the camera round the aircraft in the orbit view; the wheel moves the chase and orbit
// cameras in and out.
#include <cstdint>
#include <filesystem>
#include <memory>

#include <QImage>
#include <QWidget>
#include <QPoint>
#include <osg/ref_ptr>

#include "fdm/rt/snapshot.h"
#include "flightsim/window/units.h"
#include "scene/scene.h"

namespace osgViewer {
class Viewer;
class GraphicsWindowEmbedded;
}  // namespace osgViewer

namespace flightsim::window {

class SceneView : public QWidget {
  Q_OBJECT

 public:
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  /// The snapshot the next frame draws (asks for a repaint).
  void show_snapshot(const fdm::rt::Snapshot& s);
  const fdm::rt::Snapshot& snapshot() const { return snapshot_; }
  void set_view(scene::View v);
  scene::View view() const { return request_.view; }
  /// The cameras' settings: the head's turn in the cockpit (the mouse pans it), the chase and orbit distances.
  const scene::ViewParameters& view_parameters() const { return request_.view_parameters; }
  void set_hud(bool on);
  /// Draws the world over this terrain (a flight's or a replay's: a user's elevation file, or
  /// the generated default); the scene is rebuilt when it differs from the one drawn.
  void set_terrain(const fdm::HeightfieldParameters& terrain);
  /// The aircraft drawn (scene::Scene::set_aircraft; throws on a bad visual.xml and keeps the
  /// model). Its shader variants are compiled at the next frame, before it is drawn.
  void set_aircraft(const std::filesystem::path& aircraft_dir);
  /// A hat's or the look keys' push on the cockpit view's head over dt_s (scene::hat_pan); x, y
  /// -1, 0 or +1. Nothing in the other views.
  void hat_pan(int x, int y, double dt_s);
  bool hud() const { return hud_; }
  /// The HUD's units.
  void set_units(Units u);
  Units units() const { return units_; }
  /// The date and the local time at simulated time zero; the sun moves on with simulated time.
  void set_time_of_day(int day_of_year, double local_time_h);
  /// Frames drawn so far (the benchmark counts them).
  std::uint64_t frames() const { return frames_; }
  const scene::Scene& scene() const { return *scene_; }
  /// Empty, or the scene's shader error found at the first frame.
  const QString& gl_error() const { return gl_error_; }
  /// A frame drawn now and read back (the view's pixels for a window screenshot: QWidget::grab
  /// does not see a native child window's). Null before the view is first shown.
  QImage grab_frame();
  /// The HUD of the snapshot shown, painted on a device (the view's window after each frame; an
  /// image in the tests, to compare with what the GL paint engine drew).
  void paint_hud(QPaintDevice& device) const;

 signals:
  void view_changed(flightsim::scene::View v);

 protected:
  // The native window's mouse and keys are sent on to this widget (Surface), so that they reach
  // these handlers and the main window's key filter as a QOpenGLWidget's did.
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;

 private:
  class Surface;
  friend class Surface;
  void initialize_gl();
  void resize_gl(int w, int h);
  void paint_gl();
  void request_frame();
  void prepare_shaders();

  Surface* surface_;  // owned by its container, a child of this widget
  std::unique_ptr<scene::Scene> scene_;
  osg::ref_ptr<osgViewer::Viewer> viewer_;
  osg::ref_ptr<osgViewer::GraphicsWindowEmbedded> window_;
  fdm::rt::Snapshot snapshot_;
  scene::FrameRequest request_;
  double start_time_h_ = 12.0;
  Units units_ = Units::Aviation;
  bool hud_ = false, checked_ = false;
  std::uint64_t frames_ = 0;
  QPoint drag_;
  QString gl_error_;
};

}  // namespace flightsim::window
