#pragma once
// The FDM thread's per-step stream for a recorder: every integrated step with the inputs it
// used and the state it reached, and every command, event and fault with the step at which it
// happened, in one ordered stream (SpscRing<StreamRecord>). Everything is in plain arrays, so
// the records are trivially copyable and pushing one neither allocates nor locks.
//
// `serial` counts the steps integrated since the runtime was made (it never goes back, unlike
// the simulation's step count, which a reset sets to zero): a command with serial k was applied
// after the k-th step and before the next one. That is all re-simulation needs to know.
#include <array>
#include <cstdint>
#include <variant>

#include "fdm/controls.h"
#include "fdm/rigid_body.h"
#include "fdm/rt/command.h"
#include "fdm/rt/snapshot.h"
#include "fdm/simulation.h"

namespace fdm::rt {

/// InitialConditions without Eigen or std::optional.
struct PlainInitialConditions {
  double latitude_rad = 0.0, longitude_rad = 0.0, height_m = 0.0;
  std::array<double, 3> vel_ned_mps{};
  bool has_airspeed = false;
  double airspeed_mps = 0.0, alpha_rad = 0.0, beta_rad = 0.0;
  double roll_rad = 0.0, pitch_rad = 0.0, heading_rad = 0.0;
  std::array<double, 3> omega_body_rps{};
  bool in_flight = false;                 // components as in steady flight (engines running)
  std::uint32_t component_count = 0;      // given component states (a trimmed start), else 0
  std::array<double, kMaxComponentStates> components{};
};
PlainInitialConditions to_plain(const InitialConditions& ic);
InitialConditions from_plain(const PlainInitialConditions& p);

/// RigidBodyState without Eigen.
struct PlainState {
  std::array<double, 3> pos_ecef_m{};
  std::array<double, 4> att_ecef_wxyz{1.0, 0.0, 0.0, 0.0};
  std::array<double, 3> vel_body_mps{};
  std::array<double, 3> omega_body_rps{};
  std::uint32_t component_count = 0;
  std::array<double, kMaxComponentStates> components{};
};
PlainState to_plain(const RigidBodyState& s);
/// The same into `out`, writing only the components the state has (no copy of the whole array).
void to_plain(const RigidBodyState& s, PlainState& out);
RigidBodyState from_plain(const PlainState& p);

/// The state after a step (or, with serial 0 and step 0, the state the thread started from).
struct StepRecord {
  std::uint64_t serial = 0;
  std::uint64_t step = 0;  // the simulation's step count after the step
  Controls inputs;         // the inputs the step used
  PlainState state;
};

/// A command as the FDM thread applied it (a vehicle travels by name only).
struct CommandRecord {
  std::uint64_t serial = 0;
  Command::Kind kind = Command::Kind::Pause;
  bool accepted = true;  // false: rejected (out-of-range factor, no vehicle)
  double value = 1.0;
  Freezes freezes;
  PlainInitialConditions initial;
  std::array<char, 48> vehicle_name{};
};

struct EventRecord {
  std::uint64_t serial = 0;
  Event event;
};

/// Integration stopped: the step after `serial` failed and was undone.
struct FaultRecord {
  std::uint64_t serial = 0;
  Fault fault;
};

using StreamRecord = std::variant<StepRecord, CommandRecord, EventRecord, FaultRecord>;

}  // namespace fdm::rt
