#pragma once
// What the FDM thread publishes after every cycle, for any number of readers (renderer,
// instruments, recorder, network). Trivially copyable, so it travels through a seqlock.
#include <array>
#include <cstdint>

#include "fdm/controls.h"
#include "fdm/instruments.h"
#include "fdm/trajectory.h"

namespace fdm::rt {

enum class RunState : std::uint8_t { Starting, Running, Paused, Faulted, Stopped };

/// Running figures of the loop. Durations in nanoseconds; percentiles from LatencyHistogram.
struct Telemetry {
  std::int64_t step_compute_last_ns = 0, step_compute_p50_ns = 0, step_compute_p99_ns = 0, step_compute_max_ns = 0;
  std::int64_t lateness_p50_ns = 0, lateness_p99_ns = 0, lateness_max_ns = 0;
  std::uint64_t cycles = 0;            // wake-ups that ran at least one step
  std::uint64_t catch_up_steps = 0;    // steps run beyond the first of a cycle (after a stall)
  std::uint64_t dropped_steps = 0;     // steps given up beyond the catch-up bound
  std::uint64_t sample_overruns = 0;   // samples lost because the reader fell behind
  std::uint64_t record_overruns = 0;   // step-stream records lost because the recorder fell behind
  std::uint64_t rejected_commands = 0; // commands that could not be applied (see the fault text)
};

/// Why integration stopped: the first variable found non-finite or diverging.
struct Fault {
  bool active = false;
  std::array<char, 48> variable{};   // e.g. "vel_body_mps.z"
  double time_s = 0.0;               // simulated time of the last good state
  std::uint64_t step = 0;
  double value = 0.0;                // what it became
  Controls inputs;                   // the inputs of the failed step
};

/// A limit of the vehicle exceeded, reported once when it is first exceeded (and again after the
/// state has come back within it). The crash conditions:
///  - GroundImpact: the body origin went below the terrain (for a vehicle without gear, any
///    contact);
///  - HardLanding: the landing gear touched down sinking faster than the gear can absorb
///    (RuntimeConfig::crash_sink_rate_mps);
///  - StructureStrike: a structure point (the centre of a mass element: engine, wing, tail, not a
///    wheel) reached the ground;
///  - StrutOverTravel: a landing-gear strut compressed beyond its stroke (it bottomed: the load
///    went into the structure). Value: the compression [m]; limit: the stroke [m].
enum class EventKind : std::uint8_t { OverG, UnderG, Overspeed, GroundImpact, HardLanding, StructureStrike, StrutOverTravel };
struct Event {
  EventKind kind = EventKind::OverG;
  double time_s = 0.0;
  double value = 0.0;  // load factor [g], indicated airspeed [m/s], descent or sink speed [m/s]
  double limit = 0.0;
};
inline constexpr std::size_t kRecentEvents = 8;

/// Freezes: what stays fixed while time goes on.
struct Freezes {
  bool position = false;
  bool attitude = false;
  bool fuel = false;      // the tanks keep their contents
};

struct Snapshot {
  std::uint64_t sequence = 0;     // publications so far (strictly increasing)
  std::uint64_t step = 0;         // integration steps since the last reset
  double time_s = 0.0;            // simulated time
  RunState run_state = RunState::Starting;
  double time_acceleration = 1.0;
  Freezes freezes;
  // The full state (as RigidBodyState, in plain arrays so the snapshot is trivially copyable).
  std::array<double, 3> pos_ecef_m{};
  std::array<double, 4> att_ecef_wxyz{1.0, 0.0, 0.0, 0.0};
  std::array<double, 3> vel_body_mps{};
  std::array<double, 3> omega_body_rps{};
  TrajectoryPoint sample{};       // position, velocities, attitude, air data
  Controls controls;              // the inputs of the last step
  /// The control surfaces' positions (Simulation::surfaces: the inputs through the flight
  /// controls, the actuators where they are): what the scene and the panel draw.
  Controls surfaces;
  InstrumentData instruments;
  Telemetry telemetry;
  Fault fault;
  std::uint64_t event_count = 0;                       // events since the runtime started
  std::array<Event, kRecentEvents> recent_events{};    // event n is at (n - 1) % kRecentEvents
};

}  // namespace fdm::rt
