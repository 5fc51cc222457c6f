// The Cessna 172P (data/aircraft/c172): one full RK4 step (four force evaluations of two
// half-wings, two stabilizers, fuselage, rate damping, three gear legs, engine and propeller),
// plus the once-per-step engine and gear updates and the fuel burn; in cruise and on the ground.
#include <benchmark/benchmark.h>

#include <memory>

#include "fdm/piston_engine.h"
#include "fdm/scenario.h"
#include "fdm/simulation.h"
#include "fdm/trim.h"
#include "fdm/vehicle_reader.h"

namespace {

std::shared_ptr<const fdm::Vehicle> c172() {
  static const auto v = fdm::load_vehicle(FLIGHTSIM_DATA_DIR "/aircraft/c172/aircraft.xml");
  return v;
}

// Trimmed cruise at 3000 ft, 100 KCAS (the hands-off cruise scenario); reset every 10 minutes
// of flight so it stays there.
void BM_C172_Step_Cruise(benchmark::State& state) {
  const fdm::Scenario sc = fdm::load_scenario(FLIGHTSIM_DATA_DIR "/scenarios/c172/cruise.xml");
  fdm::Simulation sim(c172(), sc.environment(), sc.initial, sc.step_s);
  std::uint64_t n = 0;
  for (auto _ : state) {
    sim.step(sc.controls);
    if (++n % 120000 == 0) sim.reset();
  }
  benchmark::DoNotOptimize(sim.state().pos_ecef_m);
}
BENCHMARK(BM_C172_Step_Cruise);

// The same with the fuel frozen: no mass update per step.
void BM_C172_Step_Cruise_FuelFrozen(benchmark::State& state) {
  const fdm::Scenario sc = fdm::load_scenario(FLIGHTSIM_DATA_DIR "/scenarios/c172/cruise.xml");
  fdm::Simulation sim(c172(), sc.environment(), sc.initial, sc.step_s);
  sim.set_fuel_frozen(true);
  for (auto _ : state) sim.step(sc.controls);
  benchmark::DoNotOptimize(sim.state().pos_ecef_m);
}
BENCHMARK(BM_C172_Step_Cruise_FuelFrozen);

// At rest on its three wheels with the parking brake set (the runway scenario: a ground start on
// runway 09 of the default airfield, engine stopped): every step computes three contacts on the
// airfield's terrain and their stick-slip friction. Until 2026-12-21 this started from a height of
// 0.9 m on flat ground, which put the wheels 0.6 m into it: the gear threw the aircraft up, it
// tumbled, fell through the ground and went NaN after about 5 s, so the figures measured before
// then are of that flight, not of an aircraft at rest.
void BM_C172_Step_OnTheGround(benchmark::State& state) {
  const fdm::Scenario sc = fdm::load_scenario(FLIGHTSIM_DATA_DIR "/scenarios/c172/runway.xml");
  fdm::Simulation sim(c172(), sc.environment(), sc.initial, sc.step_s);
  for (auto _ : state) sim.step(sc.controls);
  if (!sim.state().pos_ecef_m.allFinite()) state.SkipWithError("the braked C172 did not stay at rest");
  benchmark::DoNotOptimize(sim.state().pos_ecef_m);
}
BENCHMARK(BM_C172_Step_OnTheGround);

}  // namespace
