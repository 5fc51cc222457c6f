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
  // The R44 as bench_r44.cpp trims it: hover, 100 kt cruise, 60 kt descent at 2.5 m/s, 70 kt autorotation.
  fdm::TrimTarget t;
  t.position.height_m = 300.0;
  if (std::strcmp(which, "r44_hover") == 0) t.tas_mps = 0.0, t.climb_mps = 0.0;
  else if (std::strcmp(which, "r44_cruise") == 0) t.tas_mps = 100.0 * fdm::units::kt_mps, t.climb_mps = 0.0;
  else if (std::strcmp(which, "r44_descent") == 0) t.tas_mps = 60.0 * fdm::units::kt_mps, t.climb_mps = -2.5;
  else if (std::strcmp(which, "r44_autorotation") == 0) t.tas_mps = 70.0 * fdm::units::kt_mps, t.throttle = 0.0;
  else return std::fprintf(stderr, "unknown case %s\n", which), 2;
  const auto r44 = load("r44");
  fdm::Environment env;
  env.terrain = nullptr;
  const fdm::TrimResult trimmed = fdm::trim(*r44, env, t);
  if (!trimmed.converged) return std::fprintf(stderr, "R44 trim did not converge\n"), 1;
  fdm::Simulation sim(r44, env, trimmed.initial, 0.005);
  // The descents are reset every 400 steps, as the benchmarks do, to stay on the descent path; hover
  // and cruise fly on hands-off (their long runs drift: the descending drift in hover).
  const bool reset = t.climb_mps.value_or(-1.0) < 0.0;
  for (int i = 0; i < steps; ++i) {
    if (reset && i > 0 && i % 400 == 0) sim.reset();
    sim.step(trimmed.controls);
  }
  return print_state(which, steps, sim.state());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) return std::fprintf(stderr, "usage: %s brick|c172_cruise|c172_ground|r44_hover|r44_cruise|r44_descent|r44_autorotation STEPS\n", argv[0]), 2;
  return run(argv[1], std::atoi(argv[2]));
}
