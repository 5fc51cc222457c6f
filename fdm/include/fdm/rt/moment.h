#pragma once
// A complete simulation moment: everything a Simulation holds that changes while it flies, so
// that a simulation put back at a moment flies on exactly as the one it was taken from (bit for
// bit, given the same inputs). That is the rigid-body state with the components' continuous
// states (shaft and rotor speeds), the components' discrete states (engine running, governor,
// the tyres' friction anchors), the fuel in each tank (hence the mass properties), the inputs of
// the last step, the step count (hence the simulated time) and the freezes.
//
// Plain arrays only: a Moment is trivially copyable, so it travels through the command queue and
// the record stream without allocating, and is written to a recording field by field.
#include <array>
#include <cstdint>
#include <string>

#include "fdm/controls.h"
#include "fdm/rt/snapshot.h"
#include "fdm/rt/plain_state.h"
#include "fdm/simulation.h"

namespace fdm::rt {

inline constexpr std::size_t kMaxDiscreteStates = 64;  // the C172: 3 legs x 12, 2 half-wings x 7, 1 engine, 2 flap actuator
inline constexpr std::size_t kMaxFuelTanks = 8;

struct Moment {
  std::uint64_t step = 0;  // the simulation's step count: simulated time is step x step_s
  PlainState state;        // rigid body and continuous component states
  std::uint32_t discrete_count = 0;
  std::array<double, kMaxDiscreteStates> discrete{};
  std::uint32_t tank_count = 0;
  std::array<double, kMaxFuelTanks> fuel_kg{};
  Controls controls;  // the inputs of the last step (what the snapshot shows)
  Freezes freezes;
};

/// The moment `sim` is at. False (and `out` unchanged) when its vehicle has more discrete states
/// or tanks than a Moment holds. Allocates nothing (the FDM thread calls it).
bool capture(const Simulation& sim, const Freezes& freezes, Moment& out);

/// Why a moment does not fit a simulation's vehicle (the number of component states, discrete
/// states or tanks differs), or empty when it fits.
std::string misfit(const Simulation& sim, const Moment& m);

/// Puts `sim` at moment `m`; its initial conditions (what reset() returns to) stay. Throws
/// std::invalid_argument when the moment does not fit the vehicle (misfit()). Allocates nothing.
void restore(Simulation& sim, const Moment& m);

}  // namespace fdm::rt
