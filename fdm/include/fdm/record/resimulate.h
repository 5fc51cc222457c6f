#pragma once
// Re-simulation: the recorded initial conditions, commands and inputs run through the FDM again
// (fdm::rt::integrate_step, the FDM thread's own step), every state compared bit for bit with
// the recorded one.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "fdm/record/recording.h"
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

}  // namespace fdm::record
