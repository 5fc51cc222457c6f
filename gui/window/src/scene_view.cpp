#include "flightsim/window/scene_view.h"

#include <algorithm>
#include <cmath>

#include <QCoreApplication>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QOpenGLWindow>
#include <QPainter>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <osgViewer/Viewer>

#include "flightsim/paths.h"
#include "scene/shader_warm_up.h"

namespace flightsim::window {
namespace {

// The scene with the installed (or build tree's) shaders, not the source tree's.
scene::SceneOptions scene_options() {
  scene::SceneOptions o;
  o.shader_dir = paths::find_resources().shader_dir();
  return o;
}

}  // namespace

// The native window the view draws in. Its mouse and key events go on to the SceneView widget:
// its own handlers, and the main window's key filter, which looks at widgets only.
class SceneView::Surface : public QOpenGLWindow {
 public:
  explicit Surface(SceneView& view) : view_(view) {}

 protected:
  void initializeGL() override { view_.initialize_gl(); }
  void resizeGL(int w, int h) override { view_.resize_gl(w, h); }
  void paintGL() override { view_.paint_gl(); }
  bool event(QEvent* e) override {
    switch (e->type()) {
      case QEvent::MouseButtonPress:
      case QEvent::MouseButtonRelease:
      case QEvent::MouseMove:
      case QEvent::Wheel:
      case QEvent::KeyPress:
      case QEvent::KeyRelease: return QCoreApplication::sendEvent(&view_, e);
      default: return QOpenGLWindow::event(e);
    }
  }

 private:
  SceneView& view_;
};

SceneView::SceneView(QWidget* parent)
    : QWidget(parent), surface_(new Surface(*this)), scene_(std::make_unique<scene::Scene>(scene_options())) {
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(320, 180);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  QWidget* container = QWidget::createWindowContainer(surface_, this);  // takes the window
  container->setFocusPolicy(Qt::StrongFocus);
  layout->addWidget(container);
  viewer_ = new osgViewer::Viewer;
  viewer_->setThreadingModel(osgViewer::Viewer::SingleThreaded);  // Qt owns the context and the thread
  window_ = viewer_->setUpViewerAsEmbeddedInWindow(0, 0, 640, 360);
  viewer_->setKeyEventSetsDone(0);  // Esc is the pilot's, not the viewer's
  viewer_->setQuitEventSetsDone(false);
  osg::Camera* cam = viewer_->getCamera();
  cam->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
  cam->setClearColor(osg::Vec4(0, 0, 0, 1));
  cam->setDrawBuffer(GL_BACK);  // the window's own double-buffered surface, no FBO of Qt's
  cam->setReadBuffer(GL_BACK);
  viewer_->setSceneData(scene_->root());
}

SceneView::~SceneView() {
  surface_->makeCurrent();  // GL objects are freed in their own context (a no-op if never shown)
  viewer_ = nullptr;
  window_ = nullptr;
  scene_.reset();
  surface_->doneCurrent();
}

void SceneView::request_frame() { surface_->update(); }

QImage SceneView::grab_frame() {
  if (!surface_->isValid()) return {};
  surface_->makeCurrent();
  paint_gl();
  return surface_->grabFramebuffer();  // the back buffer just drawn
}

void SceneView::show_snapshot(const fdm::rt::Snapshot& s) {
  snapshot_ = s;
  request_frame();
}

void SceneView::set_view(scene::View v) {
  if (v == request_.view) return;
  request_.view = v;
  emit view_changed(v);
  request_frame();
}

void SceneView::hat_pan(int x, int y, double dt_s) {
  if (request_.view != scene::View::Cockpit || (x == 0 && y == 0)) return;
  scene::hat_pan(request_.view_parameters, x, y, dt_s);
  request_frame();
}

void SceneView::set_terrain(const fdm::HeightfieldParameters& terrain) {
  if (scene_->terrain().parameters() == terrain) return;  // the generator's inputs, the airfield's paving too
  scene::SceneOptions o = scene_options();
  o.terrain = terrain;
  surface_->makeCurrent();  // the old scene's GL objects are freed in their context (a no-op before the first show)
  auto next = std::make_unique<scene::Scene>(o);
  viewer_->setSceneData(next->root());
  scene_ = std::move(next);
  surface_->doneCurrent();
  checked_ = false;  // the new scene's shaders are checked at its first frame
  request_frame();
}

void SceneView::set_aircraft(const std::filesystem::path& aircraft_dir) {
  scene_->set_aircraft(aircraft_dir);
  checked_ = false;  // a new model may bring new shader variants (the rotor's disc)
  request_frame();
}

void SceneView::set_hud(bool on) {
  hud_ = on;
  request_frame();
}

void SceneView::set_units(Units u) {
  units_ = u;
  request_frame();
}

void SceneView::set_time_of_day(int day_of_year, double local_time_h) {
  request_.day_of_year = day_of_year;
  start_time_h_ = local_time_h;
}

void SceneView::initialize_gl() { viewer_->realize(); }

void SceneView::resize_gl(int w, int h) {
  const qreal r = surface_->devicePixelRatio();
  const int pw = static_cast<int>(w * r), ph = static_cast<int>(h * r);
  window_->resized(0, 0, pw, ph);
  window_->getEventQueue()->windowResize(0, 0, pw, ph);
  viewer_->getCamera()->setViewport(0, 0, pw, ph);
  request_.aspect = ph > 0 ? static_cast<double>(pw) / ph : 1.0;
}

void SceneView::paint_gl() {
  window_->setDefaultFboId(surface_->defaultFramebufferObject());  // RTT passes must come back to it
  request_.local_time_h = std::fmod(start_time_h_ + snapshot_.time_s / 3600.0, 24.0);
  if (!checked_) prepare_shaders();
  const scene::FrameCamera fc = scene_->update(snapshot_, request_);
  osg::Camera* cam = viewer_->getCamera();
  cam->setViewMatrix(fc.view);
  cam->setProjectionMatrix(fc.projection);
  cam->setCullMask(fc.cull_mask);
  cam->setLODScale(fc.lod_scale);  // the tower's zoom must not magnify a coarse terrain level
  viewer_->frame(snapshot_.time_s);
  ++frames_;
  if (hud_) {
    // OSG sets the pixel-unpack state for its texture uploads and leaves it; Qt's glyph cache
    // uploads under whatever is set and expects GL's defaults: without them the HUD's figures came
    // out smeared. OSG does not track this state (it sets it before every upload), so it is safe
    // to put back here, unlike the state the platform notes say not to reset.
    QOpenGLFunctions* gl = surface_->context()->functions();
    gl->glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    gl->glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    paint_hud(*surface_);
  }
}

// Once per scene and aircraft, before their first frame: the shaders' errors are found (and
// shown), and every shader variant is compiled now rather than as a hitch when it first comes into
// sight (scene::warm_up_shaders; it leaves the scene updated for the night, so update() follows).
void SceneView::prepare_shaders() {
  checked_ = true;
  try {
    scene_->shaders().check(*viewer_->getCamera()->getGraphicsContext()->getState());
    scene::warm_up_shaders(*viewer_, *scene_, snapshot_, request_);
  } catch (const std::exception& e) {
    gl_error_ = QString::fromUtf8(e.what());
  }
}

// Green flight data over the view: airspeed, altitude, heading, climb, and a horizon line.
void SceneView::paint_hud(QPaintDevice& device) const {
  const fdm::InstrumentData& in = snapshot_.instruments;
  QPainter p(&device);
  p.setRenderHint(QPainter::Antialiasing);
  const QColor green(60, 255, 90);
  p.setPen(QPen(green, 2));
  QFont f = p.font();
  f.setPixelSize(std::max(12, device.height() / 30));
  f.setBold(true);
  p.setFont(f);
  const int w = device.width(), h = device.height();
  auto text = [](Shown v, int digits = 0) {
    // What rounds to zero shows as 0, not -0 (a climb of -0.2 ft/min at rest).
    const double shown = std::abs(v.value) < 0.5 * std::pow(10.0, -digits) ? 0.0 : v.value;
    return QString("%1 %2").arg(shown, 0, 'f', digits).arg(v.unit);
  };
  p.drawText(QRect(w / 2 - 300, h / 2 - 20, 160, 40), Qt::AlignRight | Qt::AlignVCenter,
             text(speed(in.indicated_airspeed_mps, units_)));
  p.drawText(QRect(w / 2 + 140, h / 2 - 20, 160, 40), Qt::AlignLeft | Qt::AlignVCenter,
             text(altitude(in.pressure_altitude_m, units_)));
  p.drawText(QRect(w / 2 - 60, 10, 120, 40), Qt::AlignCenter,
             QString("%1°").arg(std::fmod(snapshot_.sample.heading_deg + 360.0, 360.0), 3, 'f', 0, '0'));
  p.drawText(QRect(w / 2 + 140, h / 2 + 20, 200, 40), Qt::AlignLeft | Qt::AlignVCenter,
             text(vertical_speed(in.vertical_speed_mps, units_), units_ == Units::Metric ? 1 : 0));
  // The horizon: pitch moves it (at the camera's vertical field of view), roll turns it.
  const double px_per_deg = h / 50.0;
  p.translate(w / 2.0, h / 2.0);
  p.rotate(-snapshot_.sample.roll_deg);
  const double y = snapshot_.sample.pitch_deg * px_per_deg;
  p.drawLine(QPointF(-w * 0.2, y), QPointF(-w * 0.05, y));
  p.drawLine(QPointF(w * 0.05, y), QPointF(w * 0.2, y));
  p.resetTransform();
  p.drawLine(QPointF(w / 2.0 - 20, h / 2.0), QPointF(w / 2.0 + 20, h / 2.0));  // the aircraft's reference
}

void SceneView::mousePressEvent(QMouseEvent* e) {
  drag_ = e->position().toPoint();
  setFocus();
}

void SceneView::mouseMoveEvent(QMouseEvent* e) {
  if (!(e->buttons() & Qt::LeftButton)) return;
  const QPoint d = e->position().toPoint() - drag_;
  drag_ = e->position().toPoint();
  scene::ViewParameters& v = request_.view_parameters;
  if (request_.view == scene::View::Cockpit) {
    scene::pan_head(v, d.x() * 0.3, -d.y() * 0.3);  // the scene's reach of the neck; 0.3 deg per pixel
  } else {
    v.orbit_azimuth_deg = std::fmod(v.orbit_azimuth_deg + d.x() * 0.4 + 360.0, 360.0);
    v.orbit_elevation_deg = std::clamp(v.orbit_elevation_deg + d.y() * 0.3, -5.0, 85.0);
  }
  request_frame();
}

void SceneView::wheelEvent(QWheelEvent* e) {
  const double f = e->angleDelta().y() > 0 ? 0.9 : 1.0 / 0.9;
  scene::ViewParameters& v = request_.view_parameters;
  v.orbit_distance_m = std::clamp(v.orbit_distance_m * f, 8.0, 500.0);
  v.chase_distance_m = std::clamp(v.chase_distance_m * f, 8.0, 200.0);
  request_frame();
}

}  // namespace flightsim::window
