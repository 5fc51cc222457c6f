#pragma once
// The test body of the runtime tests: a 2 kg tumbling body with asymmetric inertia, flying and
// tumbling from the same start, so position, attitude and velocity all change every step.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fdm/simulation.h"

namespace flightsim::test {

inline constexpr double kDeg = 3.14159265358979323846 / 180.0;
inline constexpr double kStep = 0.01;

inline std::shared_ptr<const fdm::Vehicle> vehicle(std::string name, double mass_kg,
                                                   std::vector<std::unique_ptr<fdm::ForceModel>> models = {}) {
  fdm::MassElement e;
  e.name = "body";
  e.mass_kg = mass_kg;
  e.inertia_cm_kgm2 = fdm::inertia_tensor(0.02, 0.065, 0.075, 0.001, -0.002, 0.0015);
  return std::make_shared<const fdm::Vehicle>(std::move(name), std::vector<fdm::MassElement>{e}, std::move(models));
}

inline fdm::InitialConditions start_ic() {
  fdm::InitialConditions ic;
  ic.position = {35.0 * kDeg, -120.0 * kDeg, 3000.0};
  ic.vel_ned_mps = {50.0, -20.0, -3.0};
  ic.attitude = {10.0 * kDeg, 5.0 * kDeg, 30.0 * kDeg};
  ic.omega_body_rps = Eigen::Vector3d(10.0, 20.0, 30.0) * kDeg;
  return ic;
}

inline fdm::Environment environment() {
  fdm::Environment env;  // WGS-84 rotating, ISA, still air
  return env;
}

inline fdm::Simulation simulation(std::shared_ptr<const fdm::Vehicle> v, const fdm::InitialConditions& ic = start_ic()) {
  return fdm::Simulation(std::move(v), environment(), ic, kStep);
}

}  // namespace flightsim::test
