// The NASA check-case 3 brick (data/scenarios/nasa/atmos_03.xml): one RK4 step and its parts.
// An RK4 step is 4 derivative evaluations plus 4 state advances, the slope sum and a quaternion
// normalization; a derivative evaluation is flight_conditions + Vehicle::forces +
// rigid_body_derivative.
#include <benchmark/benchmark.h>

#include "input_ring.h"

#include <cstdint>
#include <memory>
#include <vector>

#include "fdm/environment.h"
#include "fdm/flight_conditions.h"
#include "fdm/rigid_body.h"
#include "fdm/scenario.h"
#include "fdm/simulation.h"
#include "fdm/vehicle.h"
#include "fdm/vehicle_reader.h"

namespace {
using flightsim::bench::kRing;  // states cycled through

// The scenario, its vehicle and a ring of states along its 30 s trajectory, loaded once.
struct Brick {
  fdm::Scenario scenario;
  std::shared_ptr<const fdm::Vehicle> vehicle;
  fdm::Environment env;
  std::vector<fdm::RigidBodyState> states;
  std::vector<fdm::FlightConditions> conditions;  // of each state
  std::vector<fdm::ForcesMoments> forces;         // of each state
};

const Brick& brick() {
  static const Brick b = [] {
    Brick r;
    r.scenario = fdm::load_scenario(FLIGHTSIM_DATA_DIR "/scenarios/nasa/atmos_03.xml");
    r.vehicle = fdm::load_vehicle(r.scenario.vehicle_file);  // data/aircraft/nasa_brick_damped
    r.env = r.scenario.environment();
    fdm::Simulation sim(r.vehicle, r.env, r.scenario.initial, r.scenario.step_s);
    const std::uint64_t stride = r.scenario.step_count() / kRing;  // 3000 steps -> every 2nd
    for (std::size_t i = 0; i < kRing; ++i) {
      r.states.push_back(sim.state());
      r.conditions.push_back(fdm::flight_conditions(sim.state(), r.env));
      r.forces.push_back(r.vehicle->forces(r.conditions.back()));
      for (std::uint64_t k = 0; k < (stride > 0 ? stride : 1); ++k) sim.step();
    }
    return r;
  }();
  return b;
}

fdm::Simulation make_simulation() {
  const Brick& b = brick();
  return fdm::Simulation(b.vehicle, b.env, b.scenario.initial, b.scenario.step_s);
}

// One RK4 step. The scenario is reset every duration (3000 steps, 30 s) so that the brick stays
// in the scenario's flight envelope (no drag: it would otherwise fall through the Earth); the
// reset costs about one to_ecef and is amortized over 3000 steps.
void BM_Rk4Step(benchmark::State& state) {
  fdm::Simulation sim = make_simulation();
  const std::uint64_t steps = brick().scenario.step_count();
  for (auto _ : state) {
    sim.step();
    benchmark::DoNotOptimize(sim.state());
    if (sim.step_count() >= steps) sim.reset();
  }
  state.SetItemsProcessed(state.iterations());
}

// One derivative evaluation (RK4 does four per step).
void BM_Derivative(benchmark::State& state) {
  const fdm::Simulation sim = make_simulation();
  const auto& s = brick().states;
  std::size_t i = 0;
  for (auto _ : state) {
    fdm::RigidBodyDerivative d = sim.derivative(s[i++ & (kRing - 1)]);
    benchmark::DoNotOptimize(d);
  }
  state.SetItemsProcessed(state.iterations());
}

// The breakdown of a derivative evaluation.
void BM_FlightConditions(benchmark::State& state) {
  const Brick& b = brick();
  std::size_t i = 0;
  for (auto _ : state) {
    fdm::FlightConditions c = fdm::flight_conditions(b.states[i++ & (kRing - 1)], b.env);
    benchmark::DoNotOptimize(c);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_VehicleForces(benchmark::State& state) {
  const Brick& b = brick();
  std::size_t i = 0;
  for (auto _ : state) {
    fdm::ForcesMoments f = b.vehicle->forces(b.conditions[i++ & (kRing - 1)]);
    benchmark::DoNotOptimize(f);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_RigidBodyDerivative(benchmark::State& state) {
  const Brick& b = brick();
  const fdm::MassProperties& mass = b.vehicle->mass();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & (kRing - 1);
    fdm::RigidBodyDerivative d = fdm::rigid_body_derivative(b.states[k], mass, b.forces[k], b.env.earth);
    benchmark::DoNotOptimize(d);
  }
  state.SetItemsProcessed(state.iterations());
}

// Part of rigid_body_derivative: point mass + J2 gravitation.
void BM_Gravitation(benchmark::State& state) {
  const Brick& b = brick();
  std::size_t i = 0;
  for (auto _ : state) {
    Eigen::Vector3d g = b.env.earth.gravitation_ecef(b.states[i++ & (kRing - 1)].pos_ecef_m);
    benchmark::DoNotOptimize(g);
  }
  state.SetItemsProcessed(state.iterations());
}

// The whole 30 s scenario (3000 steps, an output sample every 10 steps to a sink that discards
// it), as `flightsim run` does it without the CSV. The "step" counter is the time per RK4 step.
void BM_RunScenario_Atmos03(benchmark::State& state) {
  const Brick& b = brick();
  for (auto _ : state) {
    fdm::Simulation sim = fdm::run_scenario(b.scenario, b.vehicle, [](const fdm::TrajectoryPoint& p) {
      benchmark::DoNotOptimize(p);
    });
    benchmark::DoNotOptimize(sim.state());
  }
  state.counters["step"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(b.scenario.step_count()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_Rk4Step);
BENCHMARK(BM_Derivative);
BENCHMARK(BM_FlightConditions);
BENCHMARK(BM_VehicleForces);
BENCHMARK(BM_RigidBodyDerivative);
BENCHMARK(BM_Gravitation);
BENCHMARK(BM_RunScenario_Atmos03)->Unit(benchmark::kMillisecond);
}  // namespace
