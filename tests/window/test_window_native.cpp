// The view draws in a native child window (a QOpenGLWindow in a window container: docs/window.md).
// What the pilot types or does with the mouse while that window has the focus arrives through the
// platform's path (QTest on the QWindow goes through QWindowSystemInterface, so the shortcut map
// sees it first), as it does when the focus is on a widget: the menus' shortcuts, the look keys
// and a drag in the cockpit.
#include <QGuiApplication>
#include <QMouseEvent>
#include <QOpenGLWindow>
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

}  // namespace
}  // namespace flightsim::test
