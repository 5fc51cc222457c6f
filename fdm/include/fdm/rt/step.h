#pragma once
// One integration step exactly as the FDM thread runs it: the RK4 step, the fault check (a
// non-finite or diverging state is undone, keeping the last good state), then the freezes.
// The Runtime and re-simulation of a recording both call this, so a recording re-runs bit for
// bit by construction.
#include "fdm/controls.h"
#include "fdm/rt/snapshot.h"
#include "fdm/simulation.h"

namespace fdm::rt {

struct DivergenceLimits {
  double max_speed_mps = 1.0e4;
  double max_rate_rps = 1.0e3;
};

/// True when the step was good; false on a fault, with `fault` filled (variable, value, step,
/// time of the last good state, inputs) and the simulation back where it was.
bool integrate_step(Simulation& sim, const Controls& inputs, const Freezes& freezes, const DivergenceLimits& limits,
                    Fault& fault);

}  // namespace fdm::rt
