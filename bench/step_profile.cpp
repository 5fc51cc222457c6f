// A fixed number of RK4 steps of the NASA brick, the C172 or the R44, for callgrind: the instruction counts per
// step in docs/performance.md are the inclusive Ir of fdm::Simulation::step divided by the steps.
// Google Benchmark cannot fix its iteration count under valgrind; this program can.
//   valgrind --tool=callgrind --toggle-collect='fdm::Simulation::step*' flightsim_step_profile r44_hover 400
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "fdm/rigid_body.h"

#include "fdm/scenario.h"
#include "fdm/simulation.h"
#include "fdm/trim.h"
#include "fdm/units.h"
#include "fdm/vehicle_reader.h"

namespace {

// The final state, every bit of it (%a), to compare two builds' trajectories.
int print_state(const char* which, int steps, const fdm::RigidBodyState& s) {
  std::printf("%s %d steps:", which, steps);
  for (int i = 0; i < 3; ++i) std::printf(" %a", s.pos_ecef_m[i]);
  for (int i = 0; i < 3; ++i) std::printf(" %a", s.vel_body_mps[i]);
  for (int i = 0; i < 3; ++i) std::printf(" %a", s.omega_body_rps[i]);
  const Eigen::Vector4d q = s.att_ecef.coeffs();
  for (int i = 0; i < 4; ++i) std::printf(" %a", q[i]);
  for (Eigen::Index i = 0; i < s.components.size(); ++i) std::printf(" %a", s.components[i]);
  return std::printf("\n") < 0;
}

std::shared_ptr<const fdm::Vehicle> load(const char* name) {
  return fdm::load_vehicle(std::string(FLIGHTSIM_DATA_DIR "/aircraft/") + name + "/aircraft.xml");
}

// The same starts as bench_c172.cpp and bench_r44.cpp.
int run(const char* which, int steps) {
  const char* file = std::strcmp(which, "c172_cruise") == 0   ? FLIGHTSIM_DATA_DIR "/scenarios/c172/cruise.xml"
                     : std::strcmp(which, "c172_ground") == 0 ? FLIGHTSIM_DATA_DIR "/scenarios/c172/runway.xml"
                     : std::strcmp(which, "brick") == 0       ? FLIGHTSIM_DATA_DIR "/scenarios/nasa/atmos_03.xml"
                                                              : nullptr;
  if (file != nullptr) {  // BM_Rk4Step's brick, or the C172 as bench_c172.cpp starts it
    const fdm::Scenario sc = fdm::load_scenario(file);
    fdm::Simulation sim(fdm::load_vehicle(sc.vehicle_file), sc.environment(), sc.initial, sc.step_s);
    for (int i = 0; i < steps; ++i) sim.step(sc.controls);
    return print_state(which, steps, sim.state());
  }
  const bool hover = std::strcmp(which, "r44_hover") == 0;
  if (!hover && std::strcmp(which, "r44_cruise") != 0) return std::fprintf(stderr, "unknown case %s\n", which), 2;
  const auto r44 = load("r44");
  fdm::Environment env;
  env.terrain = nullptr;
  fdm::TrimTarget t;
  t.position.height_m = 300.0;
  t.tas_mps = hover ? 0.0 : 100.0 * fdm::units::kt_mps;
  t.climb_mps = 0.0;
  const fdm::TrimResult trimmed = fdm::trim(*r44, env, t);
  if (!trimmed.converged) return std::fprintf(stderr, "R44 trim did not converge\n"), 1;
  fdm::Simulation sim(r44, env, trimmed.initial, 0.005);
  for (int i = 0; i < steps; ++i) sim.step(trimmed.controls);
  return print_state(which, steps, sim.state());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) return std::fprintf(stderr, "usage: %s brick|c172_cruise|c172_ground|r44_hover|r44_cruise STEPS\n", argv[0]), 2;
  return run(argv[1], std::atoi(argv[2]));
}
