#pragma once
// The FDM on its own real-time thread.
//
// One Runtime owns one Simulation and runs it on a dedicated std::thread at the simulation's
// fixed step, paced against absolute deadlines of a monotonic clock (Pacer). Other threads talk
// to it only through lock-free channels, so none of them can block it:
//   commands   -> MpmcQueue<Command>, applied in order at step boundaries;
//   pilot input -> Seqlock<Controls>, the latest value, read once per step;
//   state out  <- Seqlock<Snapshot>, read by any number of readers at their own rate;
//   samples    <- SpscRing<TrajectoryPoint>, every Nth step, for one reader of the trajectory;
//   records    <- SpscRing<StreamRecord>, every step with its inputs, every command, event and
//                 fault, in order, for one recorder (fdm/rt/step_record.h).
// The hot path (integrate, publish) allocates nothing, takes no lock and does no I/O.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string_view>
#include <thread>

#include "fdm/rt/clock.h"
#include "fdm/rt/command.h"
#include "fdm/rt/latency_histogram.h"
#include "fdm/rt/mpmc_queue.h"
#include "fdm/rt/pacer.h"
#include "fdm/rt/seqlock.h"
#include "fdm/rt/snapshot.h"
#include "fdm/rt/snapshot_source.h"
#include "fdm/rt/spsc_ring.h"
#include "fdm/rt/step.h"
#include "fdm/rt/step_record.h"
#include "fdm/simulation.h"

namespace fdm::rt {

struct RuntimeConfig {
  /// Wall-clock period of one cycle of the thread, a whole multiple of the simulation's step;
  /// 0 means one step per cycle. An aircraft that needs a small step (1 ms, say) runs several
  /// steps per cycle (10 in a 10 ms frame) instead of waking up at 1 kHz.
  double frame_s = 0.0;
  /// Catch-up bound: after a stall at most this much simulated time is run back to back; the
  /// rest is dropped and counted. Simulated time never lags the schedule by more.
  double max_lag_s = 0.05;
  /// Ask for SCHED_FIFO at this priority; without permission fall back to SCHED_OTHER with a
  /// 1 ns timer slack.
  bool realtime_priority = true;
  int fifo_priority = 40;
  std::size_t command_capacity = 64;
  /// Sample stream for a recorder: capacity in samples (0: none) and the steps between samples.
  std::size_t sample_capacity = 0;
  std::uint64_t sample_every_steps = 1;
  /// Per-step stream for a recorder: capacity in records (0: none). A recorder that drains it
  /// every 0.1 s at 100 Hz needs some 10 records a cycle; the default room of a recorder is
  /// several seconds (fdm/record/recorder.h).
  std::size_t record_capacity = 0;
  /// Divergence limits: a state beyond them is a fault, like a non-finite one.
  double max_speed_mps = 1.0e4;
  double max_rate_rps = 1.0e3;
  /// A touchdown on the landing gear sinking faster than this is a crash (EventKind::HardLanding).
  /// 3.66 m/s (12 ft/s): the largest limit descent velocity of a normal-category airplane's
  /// gear, 10 ft/s (14 CFR 23.473(d)), times the 1.2 at which it must still absorb the reserve
  /// energy without failing (23.727); beyond that the gear is expected to fail.
  double crash_sink_rate_mps = 3.66;  // for a vehicle whose <limits> give no max_touchdown_sink_rate
  /// Stop by itself after this many steps since the last reset (0: run until shut down).
  std::uint64_t end_step = 0;
  /// Longest single sleep, so commands are seen promptly even with long steps or while paused.
  double max_sleep_s = 0.01;
  /// One line when the thread starts, saying which scheduling policy it got. Default: stderr.
  std::function<void(std::string_view)> log;
};

class Runtime final : public SnapshotSource {
 public:
  /// `clock` must outlive the runtime; nullptr means the process's monotonic clock.
  Runtime(Simulation sim, RuntimeConfig config = {}, Clock* clock = nullptr);
  ~Runtime() override;  // shuts the thread down and joins it
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;

  void start();
  /// Sends Shutdown and waits for the thread to end.
  void stop();
  /// Waits for the thread to end by itself (after RuntimeConfig::end_step, or a Shutdown).
  void join();
  bool joinable() const { return thread_.joinable(); }

  /// From any thread. False if the queue is full (the command is not applied).
  bool send(Command c);
  /// From any one thread at a time (the input thread): the inputs for the next steps.
  void set_inputs(const Controls& c) { inputs_.store(c); }
  /// From any thread, at any rate.
  Snapshot snapshot() const override { return snapshot_.load(); }
  std::uint64_t snapshot_version() const override { return snapshot_.version(); }
  /// From one recorder thread: the next sample of the stream, if any.
  std::optional<TrajectoryPoint> next_sample() { return samples_ ? samples_->pop() : std::nullopt; }
  /// From one recorder thread: the next record of the per-step stream, if any.
  std::optional<StreamRecord> next_record() { return records_ ? records_->pop() : std::nullopt; }
  const RuntimeConfig& config() const { return config_; }

  /// The simulation, for inspection once the thread has stopped (not while it runs).
  const Simulation& simulation() const { return sim_; }

 private:
  void run();
  void choose_scheduling();
  void apply(Command& c);
  void run_due_steps();
  bool integrate_one();  // false on a fault
  void publish();
  void check_limits(const InstrumentData& d);
  void raise(EventKind kind, double value, double limit);
  void record(const StreamRecord& r);
  void record_command(const Command& c);
  void record_step();
  void record_moment();

  Simulation sim_;
  RuntimeConfig config_;
  MonotonicClock monotonic_;
  Clock& clock_;
  int steps_per_frame_;
  Pacer pacer_;
  MpmcQueue<Command> commands_;
  Seqlock<Controls> inputs_;
  Seqlock<Snapshot> snapshot_;
  std::unique_ptr<SpscRing<TrajectoryPoint>> samples_;
  std::unique_ptr<SpscRing<StreamRecord>> records_;
  std::thread thread_;
  std::atomic<bool> finished_{false};  // set by the thread as its last act (for stop())

  // Owned by the FDM thread only.
  RunState state_ = RunState::Starting;
  Freezes freezes_;
  Fault fault_;
  Telemetry telemetry_;
  LatencyHistogram compute_hist_, lateness_hist_;
  std::uint64_t published_ = 0;
  std::uint64_t serial_ = 0;          // steps integrated since construction (never reset)
  bool recorded_start_ = false;       // the starting state went into the record stream
  std::uint64_t event_count_ = 0;
  std::array<Event, kRecentEvents> recent_events_{};
  bool over_g_ = false, under_g_ = false, overspeed_ = false, below_ground_ = false;  // edge detection
  bool bottomed_ = false;            // a strut beyond its stroke at the last publication
  bool structure_down_ = false;
  bool touching_ = true;             // wheels on the ground at the last publication
  double last_vertical_speed_ = 0.0;  // at the last publication (the sink rate before a touchdown)
  void forget_motion();              // after a jump of the state (reset, reposition, restore)
  bool shutdown_ = false;
};

}  // namespace fdm::rt
