#pragma once
// Re-simulation: the recorded initial conditions, commands and inputs run through the FDM again
// (fdm::rt::integrate_step, the FDM thread's own step), every state compared bit for bit with
// the recorded one.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "fdm/record/recording.h"
#include "fdm/rt/moment.h"
#include "fdm/simulation.h"

namespace fdm::record {

struct Divergence {
  std::uint64_t serial = 0;     // of the first frame that differs
  double time_s = 0.0;          // simulated time of that frame
  std::string variable;         // e.g. "vel_body_mps.z", "step", "components[0]"
  double recorded = 0.0, resimulated = 0.0;
};

struct ResimulationResult {
  std::uint64_t frames_checked = 0;
  std::optional<Divergence> divergence;
  /// Why the check stopped before the last frame without a divergence (a gap in the frames, a
  /// change of vehicle, a fault that did not happen again); empty when it went to the end.
  std::string incomplete;
  bool identical() const { return !divergence && incomplete.empty(); }
};

/// `sim` must be the header's simulation at its initial conditions (session.h: simulation_of).
/// `progress` (optional) is called with the fraction done, now and then.
ResimulationResult resimulate(const Recording& rec, Simulation sim,
                              const std::function<void(double)>& progress = {});

/// The complete moment of a recorded frame, for taking control from a replay: the recording
/// re-run from its start (or its starting moment) to `frame`, so the moment holds what frames do
/// not (discrete states, fuel). Send it as rt::Command::restore(moment) to a runtime flying the
/// recording's vehicle: the recorded inputs then fly the recorded frames after it, bit for bit.
struct MomentAt {
  std::optional<rt::Moment> moment;
  std::string error;  // why there is none (a gap before the frame, a change of vehicle, ...)
};
/// `sim`: as for resimulate (session.h: load_simulation). Costs a re-run up to the frame (some
/// 4 us per step for the C172: 1.5 s for an hour at 100 Hz).
MomentAt moment_at(const Recording& rec, Simulation sim, std::size_t frame);

}  // namespace fdm::record
