// The Robinson R44 (data/aircraft/r44): one full RK4 step (four evaluations of the main rotor with
// its inflow iteration and flapping, the tail rotor, the drive with governor and clutch, fuselage,
// two stabilizers and four skid contacts) plus the once-per-step updates, in hover, in cruise, in a
// 60 kt descent at 2.5 m/s (500 ft/min) and in steady autorotation at 70 kt (throttle closed): the
// last two solve the inflow on its descent path (mu_z > 0). The helicopter is not stable hands-off:
// the run is reset every 2 s of flight to stay near trim.
// Then the main rotor's evaluation and its inflow solution alone, in the conditions of that cruise:
// their times against their instruction counts show how far the rotor is bound by latency. Last,
// both rotors one after the other and with their inflows solved together (RotorSystem's way), each
// evaluation waiting for the last as a step's do.
#include <benchmark/benchmark.h>

#include <array>
#include <memory>
#include <utility>
#include <numbers>

#include "fdm/main_rotor.h"
#include "fdm/simulation.h"
#include "fdm/tail_rotor.h"
#include "fdm/trim.h"
#include "fdm/units.h"
#include "fdm/vehicle_reader.h"
#include "../tests/fdm/r44_main_rotor.h"  // the R44's main rotor alone, as the tests build it

namespace {

std::shared_ptr<const fdm::Vehicle> r44() {
  static const auto v = fdm::load_vehicle(FLIGHTSIM_DATA_DIR "/aircraft/r44/aircraft.xml");
  return v;
}

void step_trimmed(benchmark::State& state, fdm::TrimTarget t) {
  fdm::Environment env;
  env.terrain = nullptr;
  t.position.height_m = 300.0;
  const fdm::TrimResult trimmed = fdm::trim(*r44(), env, t);
  if (!trimmed.converged) state.SkipWithError("R44 trim did not converge");
  fdm::Simulation sim(r44(), env, trimmed.initial, 0.005);
  std::uint64_t n = 0;
  for (auto _ : state) {
    sim.step(trimmed.controls);
    if (++n % 400 == 0) sim.reset();
  }
  benchmark::DoNotOptimize(sim.state().pos_ecef_m);
}

fdm::TrimTarget flying(double tas_mps, double climb_mps) {
  fdm::TrimTarget t;
  t.tas_mps = tas_mps;
  t.climb_mps = climb_mps;
  return t;
}

void BM_R44_Step_Hover(benchmark::State& state) { step_trimmed(state, flying(0.0, 0.0)); }
BENCHMARK(BM_R44_Step_Hover);

void BM_R44_Step_Cruise(benchmark::State& state) { step_trimmed(state, flying(100.0 * fdm::units::kt_mps, 0.0)); }
BENCHMARK(BM_R44_Step_Cruise);

void BM_R44_Step_Descent(benchmark::State& state) { step_trimmed(state, flying(60.0 * fdm::units::kt_mps, -2.5)); }
BENCHMARK(BM_R44_Step_Descent);

void BM_R44_Step_Autorotation(benchmark::State& state) {
  fdm::TrimTarget t;  // the climb solved for, at the collective full down (R44Trim.SteadyAutorotationAt70Knots)
  t.tas_mps = 70.0 * fdm::units::kt_mps;
  t.throttle = 0.0;
  step_trimmed(state, t);
}
BENCHMARK(BM_R44_Step_Autorotation);

// The flight conditions of 1024 steps of the trimmed 100 kt cruise (reset every 400 steps).
using CruiseConditions = std::array<fdm::FlightConditions, 1024>;
const CruiseConditions& cruise_conditions() {
  static const auto conditions = [] {
    fdm::Environment env;
    env.terrain = nullptr;
    fdm::TrimTarget t;
    t.position.height_m = 300.0;
    t.tas_mps = 100.0 * fdm::units::kt_mps;
    t.climb_mps = 0.0;
    const fdm::TrimResult trimmed = fdm::trim(*r44(), env, t);
    fdm::Simulation sim(r44(), env, trimmed.initial, 0.005);
    auto all = std::make_unique<CruiseConditions>();
    for (std::size_t i = 0; i < all->size(); ++i) {
      if (i % 400 == 0) sim.reset();
      sim.step(trimmed.controls);
      (*all)[i] = sim.conditions();
    }
    return all;
  }();
  return *conditions;
}

constexpr double kOmega = 1.02 * 2.0 * std::numbers::pi * 400.0 / 60.0;  // 102 % of 400 rpm

void BM_R44_MainRotor_Cruise(benchmark::State& state) {
  const fdm::MainRotor rotor(fdm::test_vehicles::r44_main_rotor());
  const CruiseConditions& c = cruise_conditions();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(rotor.evaluate(c[i++ & 1023], kOmega));
}
BENCHMARK(BM_R44_MainRotor_Cruise);

void BM_R44_InflowSolution_Cruise(benchmark::State& state) {
  const fdm::MainRotor rotor(fdm::test_vehicles::r44_main_rotor());
  const fdm::rotor::BladeParameters b =
      fdm::rotor::blade_parameters(rotor.parameters().blades, rotor.parameters().rotation);
  std::array<fdm::rotor::BladeInputs, 1024> in;
  for (std::size_t k = 0; k < in.size(); ++k) {  // each step's advance ratios and collective
    const fdm::FlightConditions& c = cruise_conditions()[k];
    const fdm::MainRotorOutput o = rotor.evaluate(c, kOmega);
    in[k].theta_0_rad = rotor.root_pitch_rad(c.controls.collective);
    in[k].mu = o.mu, in[k].mu_z = o.mu_z;
  }
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(fdm::rotor::solve_thrust_and_inflow(b, in[i++ & 1023]));
}
BENCHMARK(BM_R44_InflowSolution_Cruise);

// Both rotors at each of the cruise's conditions. Each pass's rotor speed carries +-0 times the
// last pass's thrusts (the same speed to the bit): the passes wait for each other as RK4's stages
// do, so the benchmark times the chain's latency, not a loop of overlapping calls.
template <class BothRotors>
void both_rotors_chained(benchmark::State& state, BothRotors both) {
  const fdm::MainRotor main(fdm::test_vehicles::r44_main_rotor());
  const fdm::TailRotor tail(fdm::test_vehicles::r44_tail_rotor());
  const CruiseConditions& c = cruise_conditions();
  std::size_t i = 0;
  double carry = 0.0;
  for (auto _ : state) {
    const auto [m, t] = both(main, tail, c[i++ & 1023], kOmega + carry);
    carry = 0.0 * (m.thrust_N + t.thrust_N);
  }
  benchmark::DoNotOptimize(carry);
}

void BM_R44_BothRotors_OneByOne_Cruise(benchmark::State& state) {
  both_rotors_chained(state, [](const fdm::MainRotor& m, const fdm::TailRotor& t, const fdm::FlightConditions& c,
                                double omega) { return std::pair(m.evaluate(c, omega), t.evaluate(c, omega)); });
}
BENCHMARK(BM_R44_BothRotors_OneByOne_Cruise);

void BM_R44_BothRotors_Together_Cruise(benchmark::State& state) {
  both_rotors_chained(state, [](const fdm::MainRotor& m, const fdm::TailRotor& t, const fdm::FlightConditions& c,
                                double omega) {  // as RotorSystem::rotors
    const fdm::MainRotor::Solution ms = m.solution_inputs(c, omega);
    const fdm::TailRotor::Solution ts = t.solution_inputs(c, omega);
    const auto [mi, ti] = fdm::rotor::solve_thrust_and_inflow(ms.blade, ms.in, t.blade(), ts.in);
    return std::pair(m.output(c, omega, ms, mi), t.output(c, ts, ti));
  });
}
BENCHMARK(BM_R44_BothRotors_Together_Cruise);

}  // namespace
