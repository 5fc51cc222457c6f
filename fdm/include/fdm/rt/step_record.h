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
#include "fdm/rt/moment.h"
#include "fdm/rt/plain_state.h"
#include "fdm/rt/snapshot.h"
#include "fdm/simulation.h"

namespace fdm::rt {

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

/// The complete moment after step `serial` (fdm/rt/moment.h): where the recorded stream starts
/// (the thread's start, or Command::record_moment from a recorder that joins a flight), and what
/// a Restore command put the simulation at.
struct MomentRecord {
  std::uint64_t serial = 0;
  bool complete = true;  // false: the vehicle has more internal states than a Moment holds
  Moment moment;
};

using StreamRecord = std::variant<StepRecord, CommandRecord, EventRecord, FaultRecord, MomentRecord>;

/// The FDM thread's hand-off of a step: the StepRecord of `sim` after step `serial`, written into
/// `slot` (a slot of the record ring). A slot that holds a step already (nearly all of them once
/// the ring has gone round) is overwritten in place, without constructing a new record (which
/// would zero all 32 component slots); only the components the vehicle has are copied.
void write_step(StreamRecord& slot, std::uint64_t serial, const Simulation& sim);

}  // namespace fdm::rt
