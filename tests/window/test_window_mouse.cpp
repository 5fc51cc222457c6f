// The mouse in the 3-D view: a drag in the cockpit view turns the pilot's head through the scene's
// panning API (scene::pan_head), within the neck's reach the scene sets. The look actions (a hat,
// shift + the arrows) turn it at the scene's hat rate (scene::hat_pan) through the input thread.
#include <QApplication>
#include <QMouseEvent>
#include <QTest>

#include "flightsim/window/scene_view.h"
#include "scene/camera_rig.h"
#include "window_fixture.h"

namespace flightsim::test {
namespace {

// A move with the left button held (sent directly: QTest's moves carry no buttons on every Qt).
void drag_to(QWidget& w, QPoint p) {
  QMouseEvent e(QEvent::MouseMove, QPointF(p), w.mapToGlobal(QPointF(p)), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&w, &e);
}

TEST_F(WindowTest, ADragInTheCockpitTurnsTheHeadWithinTheScenesReach) {
  window::MainWindow& w = open();
  window::SceneView& view = *w.scene_view();
  view.set_view(scene::View::Cockpit);
  const double yaw0 = view.view_parameters().cockpit_yaw_deg, pitch0 = view.view_parameters().cockpit_pitch_deg;
  const QPoint start(view.width() / 2, view.height() / 2);
  QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, start);
  // 100 px right: 30 deg at 0.3 deg per pixel (exact in binary to well under 1e-9 deg).
  drag_to(view, start + QPoint(100, 0));
  EXPECT_NEAR(view.view_parameters().cockpit_yaw_deg, yaw0 + 30.0, 1e-9);
  EXPECT_NEAR(view.view_parameters().cockpit_pitch_deg, pitch0, 1e-9);
  // Far up, three times over: the head stops at the scene's pitch limit, not beyond.
  for (int i = 1; i <= 3; ++i) drag_to(view, start + QPoint(100, -150 * i));
  EXPECT_NEAR(view.view_parameters().cockpit_pitch_deg, scene::kHeadPitchLimitDeg, 1e-9);
  QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, start + QPoint(100, -450));
}

TEST_F(WindowTest, TheLookKeysTurnTheHeadWhileHeld) {
  window::MainWindow& w = open();
  ASSERT_NE(w.session(), nullptr);
  if (!w.session()->input()) GTEST_SKIP() << "no input thread here (SDL could not start)";
  window::SceneView& view = *w.scene_view();
  view.set_view(scene::View::Cockpit);
  const double yaw0 = view.view_parameters().cockpit_yaw_deg;
  QTest::keyPress(&w, Qt::Key_Left, Qt::ShiftModifier);
  // The head turns left at the hat rate: 20 deg takes 0.22 s; 5 s is the stall allowance of a
  // loaded machine, not a speed requirement.
  EXPECT_TRUE(wait_until([&] { return view.view_parameters().cockpit_yaw_deg < yaw0 - 20.0; }, 5000));
  QTest::keyRelease(&w, Qt::Key_Left, Qt::ShiftModifier);
  QTest::qWait(100);  // the input thread's next cycles see the key up
  const double held = view.view_parameters().cockpit_yaw_deg;
  QTest::qWait(200);
  EXPECT_EQ(view.view_parameters().cockpit_yaw_deg, held);  // released: the head stays where it was turned
  EXPECT_GE(held, -scene::kHeadYawLimitDeg);
  EXPECT_EQ(w.session()->runtime().snapshot().controls.roll, 0.0);  // it looked; it did not roll
}

}  // namespace
}  // namespace flightsim::test
