// Replay: interpolation against an analytic motion (a constant-rate rotation about a fixed axis,
// for which slerp is exact, and a straight line at constant speed, for which the linear
// interpolation is exact), seeking, stepping, speeds, marks, and the snapshot channel.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

#include "fdm/record/player.h"
#include "fdm/record/session.h"
#include "fixtures.h"
#include "flight.h"

namespace {

using fdm::record::Player;

constexpr double kOmega = 2.0;  // rad/s about kAxis
const Eigen::Vector3d kAxis = Eigen::Vector3d(1.0, 2.0, -2.0) / 3.0;
const Eigen::Quaterniond kQ0(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
const Eigen::Vector3d kP0(6.378e6, 1.0e3, 2.0e3), kV(50.0, -20.0, 3.0);

Eigen::Quaterniond analytic_attitude(double t) { return kQ0 * Eigen::Quaterniond(Eigen::AngleAxisd(kOmega * t, kAxis)); }
Eigen::Vector3d analytic_position(double t) { return kP0 + kV * t; }

// 200 frames of the analytic motion; an over-g event at step 50, a reset after step 80 (the
// recorded state jumps back to the start there, and the step count starts again).
std::shared_ptr<const fdm::record::Recording> analytic_recording() {
  std::vector<fdm::rt::StreamRecord> records;
  for (std::uint64_t k = 0; k < 200; ++k) {
    const std::uint64_t step = k <= 80 ? k : k - 80;
    const double t = static_cast<double>(step) * flightsim::test::kStep;
    fdm::rt::StepRecord s;
    s.serial = k;
    s.step = step;
    const Eigen::Quaterniond q = analytic_attitude(t);
    const Eigen::Vector3d p = analytic_position(t);
    s.state.att_ecef_wxyz = {q.w(), q.x(), q.y(), q.z()};
    s.state.pos_ecef_m = {p.x(), p.y(), p.z()};
    s.state.vel_body_mps = {50.0, 0.0, 0.0};
    s.inputs.throttle = static_cast<double>(k) / 200.0;
    records.emplace_back(s);
    if (k == 50) records.emplace_back(fdm::rt::EventRecord{k, {fdm::rt::EventKind::OverG, t, 4.2, 3.8}});
    if (k == 80) {
      fdm::rt::CommandRecord c;
      c.serial = k;
      c.kind = fdm::rt::Command::Kind::Reset;
      records.emplace_back(c);
    }
  }
  return std::make_shared<const fdm::record::Recording>(
      flightsim::test::recording_of(flightsim::test::header_of_test_flight(), records));
}

Player make_player(std::shared_ptr<const fdm::record::Recording> rec) {
  auto sim = fdm::record::simulation_of(rec->header, flightsim::test::spool_vehicle());
  return Player(std::move(rec), std::move(sim));
}

Eigen::Quaterniond attitude(const fdm::rt::Snapshot& s) {
  return {s.att_ecef_wxyz[0], s.att_ecef_wxyz[1], s.att_ecef_wxyz[2], s.att_ecef_wxyz[3]};
}

TEST(Player, InterpolatesTheAttitudeBySlerpAndThePositionLinearly) {
  Player p = make_player(analytic_recording());
  for (int k : {0, 7, 42, 79})
    for (double f : {0.0, 0.25, 0.5, 0.9}) {
      const double t = (k + f) * flightsim::test::kStep;
      const fdm::rt::Snapshot s = p.snapshot_at(t);
      // Slerp between two attitudes of a rotation at constant rate about a fixed axis is that
      // rotation at the intermediate time; only rounding is left (1e-12 rad is ~1e4 ulp).
      EXPECT_LT(attitude(s).angularDistance(analytic_attitude(t)), 1e-12) << "t = " << t;
      // A point at constant velocity: linear interpolation is exact up to the rounding of
      // coordinates of 6.4e6 m (ulp 1e-9 m).
      const Eigen::Vector3d pos(s.pos_ecef_m[0], s.pos_ecef_m[1], s.pos_ecef_m[2]);
      EXPECT_LT((pos - analytic_position(t)).norm(), 1e-8) << "t = " << t;
      EXPECT_NEAR(s.time_s, t, 1e-12);
      EXPECT_NEAR(s.sample.time_s, t, 1e-12);
      EXPECT_EQ(s.step, static_cast<std::uint64_t>(k));
    }
  // Halfway, the attitude is not one of the frames': the test would fail on a held frame.
  const double mid = 10.5 * flightsim::test::kStep;
  EXPECT_GT(attitude(p.snapshot_at(mid)).angularDistance(analytic_attitude(0.10)), 0.5 * kOmega * 0.005);
}

TEST(Player, HoldsTheEarlierFrameAcrossAReset) {
  const auto rec = analytic_recording();
  Player p = make_player(rec);
  const double t = 80.5 * flightsim::test::kStep;  // between the frame before the reset and the one after
  const fdm::rt::Snapshot s = p.snapshot_at(t);
  EXPECT_EQ(s.step, 80u);
  EXPECT_LT(attitude(s).angularDistance(analytic_attitude(0.80)), 1e-15);
}

TEST(Player, SeekLandsOnTheFrameAtThatTime) {
  Player p = make_player(analytic_recording());
  EXPECT_DOUBLE_EQ(p.duration_s(), 1.99);
  for (int k : {0, 1, 33, 99, 150, 199}) {
    p.seek(k * flightsim::test::kStep);  // a frame's own time, however it rounds
    EXPECT_EQ(p.frame_at(p.time_s()), static_cast<std::size_t>(k));
    EXPECT_EQ(p.snapshot().controls.throttle, k / 200.0);
  }
  p.seek(1.234);
  EXPECT_EQ(p.frame_at(p.time_s()), 123u);
  p.seek(99.0);
  EXPECT_DOUBLE_EQ(p.time_s(), 1.99);
  p.seek(-1.0);
  EXPECT_EQ(p.time_s(), 0.0);
}

TEST(Player, PlaysAtItsSpeedStepsFramesAndStopsAtTheEnd) {
  Player p = make_player(analytic_recording());
  EXPECT_FALSE(p.playing());
  p.advance(1.0);
  EXPECT_EQ(p.time_s(), 0.0);  // paused: time stands still
  p.play();
  ASSERT_TRUE(p.set_speed(2.0));
  p.advance(0.25);
  EXPECT_DOUBLE_EQ(p.time_s(), 0.5);
  EXPECT_EQ(p.snapshot().run_state, fdm::rt::RunState::Running);
  EXPECT_FALSE(p.set_speed(16.0));
  EXPECT_FALSE(p.set_speed(0.1));
  EXPECT_EQ(p.speed(), 2.0);
  ASSERT_TRUE(p.set_speed(0.25));
  p.advance(0.4);
  EXPECT_NEAR(p.time_s(), 0.6, 1e-12);
  p.step_frames(3);
  EXPECT_FALSE(p.playing());
  EXPECT_EQ(p.frame_at(p.time_s()), 63u);
  p.step_frames(-1000);
  EXPECT_EQ(p.time_s(), 0.0);
  p.play();
  ASSERT_TRUE(p.set_speed(8.0));
  p.advance(10.0);
  EXPECT_DOUBLE_EQ(p.time_s(), 1.99);
  EXPECT_FALSE(p.playing());  // stopped at the end
  EXPECT_EQ(p.snapshot().run_state, fdm::rt::RunState::Paused);
}

TEST(Player, JumpsToEventsAndResets) {
  Player p = make_player(analytic_recording());
  ASSERT_EQ(p.marks().size(), 2u);
  ASSERT_TRUE(p.jump_to_next_mark());
  EXPECT_DOUBLE_EQ(p.time_s(), 0.5);
  EXPECT_EQ(p.marks()[0].label, "over-g");
  EXPECT_EQ(p.snapshot().event_count, 1u);
  EXPECT_EQ(p.snapshot().recent_events[0].value, 4.2);
  ASSERT_TRUE(p.jump_to_next_mark());
  EXPECT_DOUBLE_EQ(p.time_s(), 0.8);
  EXPECT_FALSE(p.jump_to_next_mark());
  ASSERT_TRUE(p.jump_to_previous_mark());
  EXPECT_DOUBLE_EQ(p.time_s(), 0.5);
  EXPECT_FALSE(p.jump_to_previous_mark());
}

// The replay feeds a SnapshotSource like the runtime's: a reader on another thread sees the
// sequence go up and never a torn snapshot (every published one has throttle = frame / 200).
TEST(Player, FeedsASnapshotChannelThatReadersOnOtherThreadsCannotTear) {
  Player p = make_player(analytic_recording());
  const fdm::rt::SnapshotSource& source = p;
  std::atomic<bool> done{false};
  std::atomic<int> torn{0}, backwards{0};
  std::thread reader([&] {
    std::uint64_t last = 0;
    while (!done.load()) {
      const fdm::rt::Snapshot s = source.snapshot();
      if (s.sequence < last) ++backwards;
      last = s.sequence;
      // (k / 200) * 200 is k only to rounding (3 / 200 * 200 = 3.0000000000000004): a torn
      // snapshot mixes two frames' words and is off by far more.
      const double k = s.controls.throttle * 200.0;
      if (std::abs(k - std::round(k)) > 1e-9 || s.time_s < 0.0) ++torn;
    }
  });
  p.play();
  for (int i = 0; i < 400 && p.playing(); ++i) p.advance(0.005);
  done = true;
  reader.join();
  EXPECT_EQ(torn.load(), 0);
  EXPECT_EQ(backwards.load(), 0);
  EXPECT_GT(source.snapshot_version(), 300u);
}

}  // namespace
