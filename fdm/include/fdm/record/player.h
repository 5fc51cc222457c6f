#pragma once
// Replay: snapshots of a recording at any time, published through the same kind of channel as
// the live FDM thread (a Seqlock behind rt::SnapshotSource), so that renderer and instruments
// cannot tell a replay from a flight.
//
// Between two recorded frames the attitude is interpolated by quaternion slerp and everything
// else linearly; across a jump of the state (a reset or a reposition) the earlier frame is held.
// Air data and instruments are computed from the interpolated state by a simulation of the
// recorded vehicle and environment.
//
// Threads: the transport controls (play, pause, speed, seek, step, jump, advance) are for one
// thread (the GUI's); snapshot() is for any thread at any rate.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fdm/record/recording.h"
#include "fdm/record/resimulate.h"
#include "fdm/rt/seqlock.h"
#include "fdm/rt/snapshot_source.h"
#include "fdm/simulation.h"

namespace fdm::record {

/// A moment worth jumping to: an event, a fault, a reset or a reposition.
struct Mark {
  double time_s = 0.0;  // on the replay timeline
  std::string label;
};

class Player final : public rt::SnapshotSource {
 public:
  static constexpr double kMinSpeed = 0.25, kMaxSpeed = 8.0;

  /// `derive`: the recording's simulation (session.h: simulation_of or load_simulation).
  /// Throws std::invalid_argument for a recording without frames.
  Player(std::shared_ptr<const Recording> rec, Simulation derive);

  /// The timeline runs from 0 (the first frame) to duration_s() (the last).
  double duration_s() const { return rec_->duration_s(); }
  double time_s() const { return t_; }
  bool playing() const { return playing_; }
  double speed() const { return speed_; }

  void play();
  void pause();
  /// 0.25 to 8; false (and no change) outside.
  bool set_speed(double factor);
  /// Clamped to the timeline.
  void seek(double time_s);
  /// Pauses and moves `n` frames (negative: back), from the frame at or before the current time.
  void step_frames(int n);
  /// To the next (previous) mark strictly after (before) the current time; false if none.
  bool jump_to_next_mark();
  bool jump_to_previous_mark();
  const std::vector<Mark>& marks() const { return marks_; }

  /// Moves the replay clock by `wall_dt_s` of wall time times the speed (when playing; at the end
  /// it pauses), then publishes the snapshot of the current time.
  void advance(double wall_dt_s);

  /// The snapshot at time `t` of the timeline, without publishing it.
  rt::Snapshot snapshot_at(double t) const;
  /// Index of the frame at or before `t`.
  std::size_t frame_at(double t) const;

  /// Taking control: the complete moment of the frame at or before the current time (the
  /// recording re-run up to it, see moment_at in resimulate.h). Send it to a runtime as
  /// rt::Command::restore(*result.moment).
  MomentAt moment() const;

  rt::Snapshot snapshot() const override { return channel_.load(); }
  std::uint64_t snapshot_version() const override { return channel_.version(); }

 private:
  void publish();
  void collect_marks();
  void fill_history(rt::Snapshot& s, std::uint64_t serial) const;

  std::shared_ptr<const Recording> rec_;
  mutable Simulation derive_;  // scratch for air data and instruments
  std::vector<Mark> marks_;
  double t_ = 0.0, speed_ = 1.0;
  bool playing_ = false;
  std::uint64_t published_ = 0;
  rt::Seqlock<rt::Snapshot> channel_;
};

}  // namespace fdm::record
