// The view draws in a native child window (a QOpenGLWindow in a window container: docs/window.md).
// What the pilot types or does with the mouse while that window has the focus arrives through the
// platform's path (QTest on the QWindow goes through QWindowSystemInterface, so the shortcut map
// sees it first), as it does when the focus is on a widget: the menus' shortcuts, the look keys
// and a drag in the cockpit. Floating a dock beside that window leaves it drawing, and the frame
// it hands a screenshot carries the HUD.
#include <QDockWidget>
#include <QGuiApplication>
#include <QMouseEvent>
#include <QOpenGLWindow>
#include <QScreen>
#include <QTest>

#include "flightsim/window/scene_view.h"
#include "window_fixture.h"

namespace flightsim::test {
namespace {

// The view's native window, focused.
QWindow* focused_view_window(window::MainWindow& w) {
  QOpenGLWindow* surface = nullptr;
  for (QWindow* win : QGuiApplication::allWindows())
    if (auto* gl = qobject_cast<QOpenGLWindow*>(win)) surface = gl;
  if (!surface) return nullptr;
  w.activateWindow();
  surface->requestActivate();
  wait_until([&] { return QGuiApplication::focusWindow() == surface; }, 3000);
  return surface;
}

TEST_F(WindowTest, AMenuShortcutTypedInTheViewsNativeWindowWorks) {
  window::MainWindow& w = open();
  QWindow* view_window = focused_view_window(w);
  ASSERT_NE(view_window, nullptr) << "the view has no native window";
  ASSERT_EQ(QGuiApplication::focusWindow(), view_window) << "the view's window did not take the focus";
  window::SceneView& view = *w.scene_view();
  view.set_view(scene::View::Chase);
  QTest::keyClick(view_window, Qt::Key_1, Qt::ControlModifier);  // View > Cockpit
  EXPECT_TRUE(wait_until([&] { return view.view() == scene::View::Cockpit; }, 2000));
  QTest::keyClick(view_window, Qt::Key_2, Qt::ControlModifier);  // View > Chase
  EXPECT_TRUE(wait_until([&] { return view.view() == scene::View::Chase; }, 2000));
}

TEST_F(WindowTest, TheLookKeysAndADragInTheViewsNativeWindowTurnTheHead) {
  window::MainWindow& w = open();
  QWindow* view_window = focused_view_window(w);
  ASSERT_NE(view_window, nullptr) << "the view has no native window";
  window::SceneView& view = *w.scene_view();
  view.set_view(scene::View::Cockpit);
  const double yaw0 = view.view_parameters().cockpit_yaw_deg;
  // A drag of 100 px to the right: 30 deg at 0.3 deg per pixel (test_window_mouse.cpp).
  const QPoint start(view_window->width() / 2, view_window->height() / 2);
  QTest::mousePress(view_window, Qt::LeftButton, Qt::NoModifier, start);
  QMouseEvent move(QEvent::MouseMove, QPointF(start + QPoint(100, 0)), view_window->mapToGlobal(QPointF(start + QPoint(100, 0))),
                   Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QGuiApplication::sendEvent(view_window, &move);  // QTest's moves carry no buttons
  QTest::mouseRelease(view_window, Qt::LeftButton, Qt::NoModifier, start + QPoint(100, 0));
  EXPECT_NEAR(view.view_parameters().cockpit_yaw_deg, yaw0 + 30.0, 1e-9);
  ASSERT_NE(w.session(), nullptr);
  if (!w.session()->input()) GTEST_SKIP() << "no input thread here (SDL could not start)";
  const double yaw1 = view.view_parameters().cockpit_yaw_deg;
  QTest::keyPress(view_window, Qt::Key_Left, Qt::ShiftModifier);
  // 20 deg takes 0.22 s at the hat rate; 5 s is the stall allowance of a loaded machine.
  EXPECT_TRUE(wait_until([&] { return view.view_parameters().cockpit_yaw_deg < yaw1 - 20.0; }, 5000));
  QTest::keyRelease(view_window, Qt::Key_Left, Qt::ShiftModifier);
}

// Pixels of the HUD's green (60, 255, 90; scene_view.cpp) without their antialiased edges:
// brighter and greener than any grass the scene draws (at most about 150 in green at noon).
bool hud_green(const QColor& c) { return c.green() > 200 && c.red() < 140 && c.blue() < 160; }

int hud_pixels(const QImage& img) {
  int n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) n += hud_green(img.pixelColor(x, y));
  return n;
}

// Intersection over union of the HUD's pixels in two images of one size.
double hud_overlap(const QImage& a, const QImage& b) {
  int both = 0, either = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) {
      const bool in_a = hud_green(a.pixelColor(x, y)), in_b = hud_green(b.pixelColor(x, y));
      both += in_a && in_b;
      either += in_a || in_b;
    }
  return either > 0 ? static_cast<double>(both) / either : 0.0;
}

TEST_F(WindowTest, TheFrameGrabbedForAScreenshotCarriesTheHudAsQtsRasterEngineDrawsIt) {
  window::MainWindow& w = open();
  window::SceneView& view = *w.scene_view();
  ASSERT_TRUE(wait_until([&] { return view.frames() > 3; }, 5000));
  view.set_hud(false);
  const QImage without = view.grab_frame();
  view.set_hud(true);
  const QImage with = view.grab_frame();
  ASSERT_FALSE(with.isNull()) << "no frame: the view has no GL surface";
  with.save("window_hud_frame.png");  // in the build folder, to look at
  // Four lines of text at 24 px and the horizon line: some thousands of pixels at 1280 x 720.
  EXPECT_GT(hud_pixels(with), 1000);
  EXPECT_LT(hud_pixels(without), 50);
  // The same HUD painted on black by the raster engine: the GL engine's solid pixels must be
  // mostly the same ones. Measured at rest on the runway (the same figures each run): 0.60-0.61
  // over the whole HUD; 0.47-0.48 with its figures smeared by OSG's pixel-unpack state (the
  // lines, which match either way, are half of the pixels). The engines' own differences
  // (antialiasing, glyph placement) keep it far from 1.
  QImage raster(with.size(), QImage::Format_RGB32);
  raster.fill(Qt::black);
  view.paint_hud(raster);
  EXPECT_GT(hud_overlap(with, raster), 0.55)
      << "the HUD's text or lines are not where Qt's raster engine puts them";
}

// A dock floated out over the view and docked back: the view's native window keeps drawing the
// scene (sky at the top, ground at the bottom) throughout, and the FDM keeps flying.
TEST_F(WindowTest, ADockFloatedOverTheNativeViewAndDockedBackLeavesItDrawing) {
  window::MainWindow& w = open();
  window::SceneView& view = *w.scene_view();
  auto* dock = w.findChild<QDockWidget*>("plots_dock");
  ASSERT_NE(dock, nullptr);
  int shots = 0;
  auto drawing = [&](const char* when) {
    const std::uint64_t before = view.frames();
    EXPECT_TRUE(wait_until([&] { return view.frames() > before + 3; }, 5000)) << when << ": no new frames";
    const QImage img = view.grab_frame();
    ASSERT_FALSE(img.isNull()) << when;
    const RegionStats sky = stats(img, QRect(0, 0, img.width(), img.height() / 5));
    const RegionStats ground = stats(img, QRect(0, img.height() * 4 / 5, img.width(), img.height() / 5));
    EXPECT_GT(sky.blue_fraction, 0.5) << when << ": mean rgb at the top " << sky.r << " " << sky.g << " " << sky.b;
    // The runway below (the chase view on the runway), the sky above: not sky at the bottom, and
    // the whole frame far from uniform.
    EXPECT_LT(ground.blue_fraction, 0.1) << when << ": sky at the bottom";
    EXPECT_GT(stats(img, img.rect()).luma_sd, 25.0) << when << ": the frame is nearly uniform";
    img.save(QString("window_dock_%1.png").arg(++shots));  // in the build folder, to look at
  };
  view.set_view(scene::View::Chase);
  drawing("docked");
  dock->show();
  dock->setFloating(true);
  const QPoint view_origin = view.mapToGlobal(QPoint(0, 0));
  dock->setGeometry(view_origin.x() + 100, view_origin.y() + 100, 400, 300);  // over the view's window
  QTest::qWait(200);
  drawing("with the dock floating over it");
  QGuiApplication::primaryScreen()->grabWindow(0).save("window_dock_screen.png");  // the X screen, to look at
  dock->setFloating(false);
  QTest::qWait(200);
  drawing("docked back");
  EXPECT_FALSE(dock->isFloating());
  ASSERT_NE(w.session(), nullptr);
  EXPECT_EQ(w.session()->runtime().snapshot().run_state, fdm::rt::RunState::Running);
}

}  // namespace
}  // namespace flightsim::test
