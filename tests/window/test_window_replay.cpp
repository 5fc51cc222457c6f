// Replay in the window: a flight recorded by the window, opened again, played, sought and
// stepped through the replay bar, with the view fed by the player.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <QDialog>

#include <QAction>
#include <QDockWidget>
#include <QPushButton>
#include <QSlider>
#include <QTest>

#include "fdm/record/player.h"
#include "flightsim/window/replay_bar.h"
#include "flightsim/window/scene_view.h"
#include "window_fixture.h"

namespace flightsim::test {
namespace {

TEST_F(WindowTest, ARecordedFlightReplaysSeeksAndStepsInTheWindow) {
  window::MainWindow& w = open();
  ASSERT_TRUE(w.fly(window::final_approach("c172", "09")));
  ASSERT_TRUE(w.session()->recording());  // every flight is recorded from its start
  ASSERT_TRUE(wait_until([&] { return w.session()->runtime().snapshot().time_s > 3.0; }, 10000));
  const std::filesystem::path file = w.session()->recording_file();
  w.action("action_record")->trigger();  // stop: the file is closed
  ASSERT_FALSE(w.session()->recording());
  ASSERT_TRUE(std::filesystem::exists(file));

  ASSERT_TRUE(w.open_replay(file));
  ASSERT_EQ(w.session(), nullptr);
  fdm::record::Player& player = *w.player();
  EXPECT_GT(player.duration_s(), 2.9);
  ASSERT_NE(w.replay_bar(), nullptr);
  EXPECT_TRUE(wait_until([&] { return w.replay_bar()->isVisible(); }, 2000));
  EXPECT_TRUE(player.playing());

  // Seek to the middle with the slider, as a drag does.
  auto* slider = w.replay_bar()->findChild<QSlider*>("replay_slider");
  ASSERT_NE(slider, nullptr);
  w.replay_bar()->findChild<QPushButton*>("replay_play")->click();  // pause
  EXPECT_FALSE(player.playing());
  slider->setSliderDown(true);
  slider->setValue(window::ReplayBar::kSliderSteps / 2);
  slider->setSliderDown(false);
  const double mid = player.duration_s() / 2;
  // One slider step is duration / 10000 (under a millisecond here).
  EXPECT_NEAR(player.time_s(), mid, player.duration_s() / window::ReplayBar::kSliderSteps);
  // What the view draws is the player's state at that time.
  ASSERT_TRUE(wait_until([&] { return std::abs(w.scene_view()->snapshot().sample.altitude_m -
                                               player.snapshot_at(player.time_s()).sample.altitude_m) < 1e-9; }, 2000));

  // A frame forward: one recorded step of 2 ms.
  const double before = player.time_s();
  w.replay_bar()->findChild<QPushButton*>("replay_step_forward")->click();
  EXPECT_NEAR(player.time_s() - before, 0.002, 0.0021);
  EXPECT_GT(player.time_s(), before);

  // Back to flying.
  w.action("action_back_to_flight")->trigger();
  ASSERT_NE(w.session(), nullptr);
  EXPECT_EQ(w.player(), nullptr);
}

double distance_m(const fdm::rt::Snapshot& a, const fdm::rt::Snapshot& b) {
  return std::hypot(a.pos_ecef_m[0] - b.pos_ecef_m[0], a.pos_ecef_m[1] - b.pos_ecef_m[1],
                    a.pos_ecef_m[2] - b.pos_ecef_m[2]);
}

double speed_mps(const fdm::rt::Snapshot& s) { return std::hypot(s.sample.vn_mps, s.sample.ve_mps, s.sample.vd_mps); }

// An R44 flight replays as the R44: its panel (the dual tachometer, not the C172's), its name in
// the title; the scene is given the same folder (Scene::set_aircraft, tested in tests/scene).
TEST_F(WindowTest, AReplayShowsTheRecordingsAircraft) {
  window::MainWindow& w = open();
  window::FlightSetup r44;
  r44.aircraft = "r44";
  ASSERT_TRUE(w.fly(r44));
  ASSERT_TRUE(wait_until([&] { return w.session()->runtime().snapshot().time_s > 1.0; }, 10000));
  const std::filesystem::path file = w.session()->recording_file();
  w.action("action_record")->trigger();  // stop: the file is closed
  ASSERT_TRUE(w.fly(window::FlightSetup{}));  // the C172 flies between
  ASSERT_NE(w.panel()->findChild<QWidget*>("airspeed"), nullptr);
  ASSERT_EQ(w.panel()->findChild<QWidget*>("dual_tachometer"), nullptr);

  ASSERT_TRUE(w.open_replay(file));
  QTest::qWait(100);  // the old panel is deleted later
  EXPECT_NE(w.panel()->findChild<QWidget*>("dual_tachometer"), nullptr) << "the replay shows the C172's panel";
  EXPECT_NE(w.panel()->findChild<QWidget*>("warning_light"), nullptr);
}

TEST_F(WindowTest, TakingControlFromAReplayFliesOnFromTheReplayedMoment) {
  window::MainWindow& w = open();
  ASSERT_TRUE(w.fly(window::final_approach("c172", "27")));
  ASSERT_TRUE(wait_until([&] { return w.session()->runtime().snapshot().time_s > 4.0; }, 12000));
  const std::filesystem::path file = w.session()->recording_file();
  w.action("action_record")->trigger();  // stop: the file is closed
  ASSERT_TRUE(w.open_replay(file));

  // Pause at 2.5 s of the recording, the moment to take over from.
  fdm::record::Player& player = *w.player();
  player.pause();
  player.seek(2.5);
  player.advance(0.0);
  const fdm::rt::Snapshot replayed = player.snapshot_at(player.time_s());
  ASSERT_GT(replayed.time_s, 2.0);
  ASSERT_GT(speed_mps(replayed), 35.0);  // on final at 90 KCAS

  // The replay bar's button (as the menu and Ctrl+T do): the flight goes on from there, live.
  w.replay_bar()->findChild<QPushButton*>("replay_take_control")->click();
  ASSERT_TRUE(wait_until([&] { return w.session() != nullptr; }, 5000));
  EXPECT_EQ(w.player(), nullptr);
  auto live = [&] { return w.session()->runtime().snapshot(); };
  ASSERT_TRUE(wait_until([&] { return live().step > 0 && live().time_s >= replayed.time_s - 1e-9; }, 5000));
  const fdm::rt::Snapshot first = live();
  // Continuous in time, place and speed: the live flight's time is the replayed moment's (not the
  // scenario's start, 0), and at its first snapshot the aircraft is where the replay left it plus
  // what it flew since (the moment is the frame at or before the replay's time: at most one
  // 2 ms frame earlier; 2 m covers the snapshot's lag of a few 10 ms wake-ups at 46 m/s).
  EXPECT_LT(first.time_s - replayed.time_s, 0.5);
  EXPECT_LT(distance_m(first, replayed), speed_mps(replayed) * (first.time_s - replayed.time_s + 0.002) + 2.0);
  EXPECT_NEAR(speed_mps(first), speed_mps(replayed), 1.0);  // held controls change it by far less in 0.5 s
  EXPECT_NEAR(first.sample.heading_deg, replayed.sample.heading_deg, 2.0);

  // It flies on: two more seconds, some 90 m further on, no fault.
  ASSERT_TRUE(wait_until([&] { return live().time_s > first.time_s + 2.0; }, 8000));
  const fdm::rt::Snapshot later = live();
  EXPECT_EQ(later.run_state, fdm::rt::RunState::Running);
  EXPECT_FALSE(later.fault.active);
  EXPECT_GT(distance_m(later, first), 70.0);
  EXPECT_GT(later.sample.altitude_m, replayed.sample.altitude_m - 50.0);  // still on final, not falling
}

TEST_F(WindowTest, AFileThatIsNotARecordingIsAMessageAndTheFlightGoesOn) {
  window::MainWindow& w = open();
  const std::filesystem::path bad = std::filesystem::temp_directory_path() / "flightsim_window_test_not_a_recording.flrec";
  {
    std::ofstream out(bad);
    out << "<scenario/> is not a recording\n";
  }
  EXPECT_FALSE(w.open_replay(bad));
  auto* box = w.findChild<QDialog*>("message_box");
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->isVisible());
  EXPECT_EQ(w.player(), nullptr);
  ASSERT_NE(w.session(), nullptr);  // still flying
  const double t = w.session()->runtime().snapshot().time_s;
  EXPECT_TRUE(wait_until([&] { return w.session()->runtime().snapshot().time_s > t + 0.2; }, 3000));
  box->reject();
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace flightsim::test
