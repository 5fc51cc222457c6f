// The main window under Xvfb: flying with a virtual joystick, what the screenshot shows, the
// menus and dialogs, a fault and its reset.
#include <cmath>

#include <QAction>
#include <QDialog>
#include <QDockWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QTest>

#include "fdm/geodesy.h"
#include "flightsim/window/new_flight_dialog.h"
#include "flightsim/window/scene_view.h"
#include "virtual_device.h"
#include "window_fixture.h"

namespace flightsim::test {
namespace {

using fdm::rt::RunState;

fdm::rt::Snapshot live(window::MainWindow& w) { return w.session()->runtime().snapshot(); }

QRect in_window(const QWidget* widget, const QWidget* window) {
  return QRect(widget->mapTo(window, QPoint(0, 0)), widget->size());
}

double distance_m(const fdm::rt::Snapshot& a, const fdm::rt::Snapshot& b) {
  return std::hypot(a.pos_ecef_m[0] - b.pos_ecef_m[0], a.pos_ecef_m[1] - b.pos_ecef_m[1],
                    a.pos_ecef_m[2] - b.pos_ecef_m[2]);
}

// Holds the stick's roll axis for `seconds` of simulated time (the FDM runs in real time).
void hold_roll(VirtualDevice& stick, Sint16 value, window::MainWindow& w, double seconds) {
  stick.axis(0, value);
  const double until = live(w).time_s + seconds;
  wait_until([&] { return live(w).time_s >= until; }, static_cast<int>(seconds * 3000) + 2000);
}

TEST_F(WindowTest, FliesTenSecondsWithAVirtualJoystickAndTheScreenshotShowsSceneAndPanel) {
  SdlJoysticks sdl;
  VirtualDevice stick(SDL_JOYSTICK_TYPE_FLIGHT_STICK, 4, 8, 1, "Window Test Stick");
  window::MainWindow& w = open();
  ASSERT_TRUE(w.fly(window::final_approach("c172", "27")));  // 1000 ft on final: room to fly
  ASSERT_TRUE(wait_until([&] { return w.session()->device_text().find("Window Test Stick") != std::string::npos; }, 5000))
      << w.session()->device_text();
  ASSERT_TRUE(wait_until([&] { return live(w).time_s > 0.2; }, 5000));
  const fdm::rt::Snapshot start = live(w);

  // The script: 3 s of right stick, 2 s centred, 3 s of left stick, 2 s centred.
  hold_roll(stick, 20000, w, 3.0);
  const double roll_right = live(w).sample.roll_deg;
  hold_roll(stick, 0, w, 2.0);
  hold_roll(stick, -20000, w, 3.0);
  const double roll_left = live(w).sample.roll_deg;
  hold_roll(stick, 0, w, 2.0);
  const fdm::rt::Snapshot end = live(w);

  // Ailerons roll a C172 at some 20-50 deg/s at this speed: 3 s of right stick banks it right
  // well past 10 deg, and 3 s of left stick (from 2 s centred) well back past it to the left.
  EXPECT_GT(roll_right, 10.0);
  EXPECT_LT(roll_left, roll_right - 20.0);
  EXPECT_GT(end.time_s - start.time_s, 9.9);
  EXPECT_GT(distance_m(start, end), 350.0);  // 10 s at 90 KCAS (46 m/s) is 460 m
  EXPECT_EQ(end.run_state, RunState::Running);
  EXPECT_FALSE(end.fault.active);

  // The window as the user sees it: sky above, ground below, a panel full of detail.
  ASSERT_TRUE(wait_until([&] { return w.scene_view()->frames() > 5; }, 5000));
  const QImage img = w.screenshot();
  img.save("window_c172_final.png");  // in the build folder, to look at
  const QRect view = in_window(w.scene_view(), &w);
  const QRect top(view.left(), view.top(), view.width(), view.height() / 5);
  const QRect bottom(view.left(), view.bottom() - view.height() / 5, view.width(), view.height() / 5);
  // A black, a uniform or a one-colour image fails each of these.
  const RegionStats sky = stats(img, top), ground = stats(img, bottom);
  EXPECT_GT(sky.blue_fraction, 0.5) << "top of the view: mean rgb " << sky.r << " " << sky.g << " " << sky.b;
  EXPECT_GT(ground.ground_fraction, 0.5) << "bottom of the view: mean rgb " << ground.r << " " << ground.g << " " << ground.b;
  ASSERT_NE(w.panel(), nullptr);
  ASSERT_TRUE(w.panel()->isVisible());
  const RegionStats panel = stats(img, in_window(w.panel(), &w));
  EXPECT_GT(panel.luma_sd, 25.0) << "the panel looks uniform";
  EXPECT_GT(w.panel()->height(), 150);
}

TEST_F(WindowTest, MenusAndDialogsOpenAndClose) {
  window::MainWindow& w = open();
  ASSERT_TRUE(wait_until([&] { return live(w).time_s > 0.2; }, 5000));
  auto trigger = [&](const char* name) {
    QAction* a = w.action(name);
    EXPECT_NE(a, nullptr) << name;
    if (a) a->trigger();
    QTest::qWait(50);
  };
  auto visible_dialog = [&](const char* name) -> QDialog* {
    QDialog* d = w.findChild<QDialog*>(name);
    return d && d->isVisible() ? d : nullptr;
  };

  trigger("action_new_flight");
  QDialog* nf = visible_dialog("new_flight_dialog");
  ASSERT_NE(nf, nullptr);
  nf->reject();
  EXPECT_TRUE(wait_until([&] { return !visible_dialog("new_flight_dialog"); }, 2000));
  for (const char* box : {"keys_box", "about_box"}) {
    trigger(box == std::string("keys_box") ? "action_keys" : "action_about");
    QDialog* d = visible_dialog(box);
    ASSERT_NE(d, nullptr) << box;
    d->reject();
    EXPECT_TRUE(wait_until([&] { return !visible_dialog(box); }, 2000)) << box;
  }
  trigger("action_controls");
  if (QDialog* c = visible_dialog("controls_dialog")) c->reject();
  else if (QDialog* info = visible_dialog("message_box")) info->reject();  // a build without the dialog
  EXPECT_TRUE(wait_until([&] { return !visible_dialog("controls_dialog"); }, 2000));

  for (auto [name, view] : {std::pair{"action_view_cockpit", scene::View::Cockpit}, {"action_view_orbit", scene::View::Orbit},
                            {"action_view_tower", scene::View::Tower}, {"action_view_chase", scene::View::Chase}}) {
    trigger(name);
    EXPECT_EQ(w.scene_view()->view(), view) << name;
  }
  const bool hud = w.scene_view()->hud();
  trigger("action_hud");
  EXPECT_NE(w.scene_view()->hud(), hud);
  trigger("action_pause");
  EXPECT_TRUE(wait_until([&] { return live(w).run_state == RunState::Paused; }, 2000));
  trigger("action_pause");
  EXPECT_TRUE(wait_until([&] { return live(w).run_state == RunState::Running; }, 2000));

  // Reposition in the air: the aircraft is 1000 ft above the field at once.
  const double field_m = w.scene_view()->scene().terrain().parameters().airfield.reference.height_m;
  trigger("action_reposition_final_09");
  EXPECT_TRUE(wait_until([&] { return live(w).sample.altitude_m > field_m + 250.0; }, 3000))
      << live(w).sample.altitude_m;
}

TEST_F(WindowTest, AnFdmFaultShowsTheMessageAndResetFliesAgain) {
  window::MainWindow& w = open();
  ASSERT_TRUE(wait_until([&] { return live(w).time_s > 1.0; }, 5000));
  ASSERT_FALSE(w.fault_box()->isVisible());
  w.session()->inject_fault();
  ASSERT_TRUE(wait_until([&] { return w.fault_box()->isVisible(); }, 5000));
  EXPECT_EQ(live(w).run_state, RunState::Faulted);
  EXPECT_TRUE(w.fault_box()->text().contains("became")) << w.fault_box()->text().toStdString();
  EXPECT_TRUE(w.fault_box()->text().contains("Reset")) << w.fault_box()->text().toStdString();
  const double faulted_at = live(w).fault.time_s;

  auto* reset = w.fault_box()->findChild<QPushButton*>("fault_reset");
  ASSERT_NE(reset, nullptr);
  reset->click();
  ASSERT_TRUE(wait_until([&] { return live(w).run_state == RunState::Running && !live(w).fault.active; }, 3000));
  EXPECT_LT(live(w).time_s, faulted_at);  // back at the start
  EXPECT_TRUE(wait_until([&] { return !w.fault_box()->isVisible(); }, 1000));
  const double t = live(w).time_s;
  EXPECT_TRUE(wait_until([&] { return live(w).time_s > t + 0.5; }, 3000));  // and it flies on
  EXPECT_FALSE(live(w).fault.active);
}

}  // namespace
}  // namespace flightsim::test
