#include "fdm/rt/moment.h"

#include <algorithm>
#include <stdexcept>

namespace fdm::rt {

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
  sim.restore(from_plain(m.state), m.step, std::span<const double>(m.discrete.data(), m.discrete_count),
              std::span<const double>(m.fuel_kg.data(), m.tank_count), m.controls);
}

}  // namespace fdm::rt
