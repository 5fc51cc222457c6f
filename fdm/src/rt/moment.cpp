#include "fdm/rt/moment.h"

#include <algorithm>
#include <stdexcept>

namespace fdm::rt {
namespace {

// Simulation::restore sets what a Simulation does not otherwise let anyone set (the discrete
// states, the fuel and the mass that follows it). Detected rather than called directly, so this
// file builds against a Simulation that does not have it yet (restore_supported() says which).
template <class S>
concept Restorable = requires(S& s, const RigidBodyState& st, std::span<const double> d, const Controls& c) {
  s.restore(st, std::uint64_t{}, d, d, c);
};

template <class S>
bool restore_into(S& sim, const Moment& m) {
  if constexpr (Restorable<S>) {
    sim.restore(from_plain(m.state), m.step, std::span<const double>(m.discrete.data(), m.discrete_count),
                std::span<const double>(m.fuel_kg.data(), m.tank_count), m.controls);
    return true;
  } else {
    (void)sim;
    (void)m;
    return false;
  }
}

}  // namespace

bool capture(const Simulation& sim, const Freezes& freezes, Moment& out) {
  const auto& discrete = sim.discrete_states();
  const auto& fuel = sim.fuel_kg();
  if (discrete.size() > kMaxDiscreteStates || fuel.size() > kMaxFuelTanks) return false;
  out.step = sim.step_count();
  to_plain(sim.state(), out.state);
  out.discrete_count = static_cast<std::uint32_t>(discrete.size());
  std::copy(discrete.begin(), discrete.end(), out.discrete.begin());
  out.tank_count = static_cast<std::uint32_t>(fuel.size());
  std::copy(fuel.begin(), fuel.end(), out.fuel_kg.begin());
  out.controls = sim.controls();
  out.freezes = freezes;
  return true;
}

std::string misfit(const Simulation& sim, const Moment& m) {
  auto differs = [](const char* what, std::size_t moment, std::size_t vehicle) {
    return std::string("the moment has ") + std::to_string(moment) + " " + what + ", the vehicle " +
           std::to_string(vehicle);
  };
  const Vehicle& v = sim.vehicle();
  if (m.state.component_count != v.continuous_state_count())
    return differs("continuous component states", m.state.component_count, v.continuous_state_count());
  if (m.discrete_count != v.discrete_state_count())
    return differs("discrete component states", m.discrete_count, v.discrete_state_count());
  if (m.tank_count != sim.fuel_kg().size()) return differs("fuel tanks", m.tank_count, sim.fuel_kg().size());
  return {};
}

void restore(Simulation& sim, const Moment& m) {
  if (const std::string why = misfit(sim, m); !why.empty()) throw std::invalid_argument("restore: " + why);
  if (!restore_into(sim, m))
    throw std::logic_error("restore: this build's Simulation cannot set discrete states and fuel (Simulation::restore)");
}

bool restore_supported() { return Restorable<Simulation>; }

}  // namespace fdm::rt
