// One US76 atmosphere evaluation (fdm/atmosphere.h).
#include <benchmark/benchmark.h>

#include "input_ring.h"

#include <random>
#include <vector>

#include "fdm/atmosphere.h"

namespace {
using flightsim::bench::kRing;
using flightsim::bench::uniform_ring;

void run(benchmark::State& state, double lo_m, double hi_m) {
  const std::vector<double> h = uniform_ring(lo_m, hi_m, 1);
  const fdm::Atmosphere atm{};
  std::size_t i = 0;
  for (auto _ : state) {
    fdm::AtmosphereState s = atm.at_geometric(h[i++ & (kRing - 1)]);
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(state.iterations());
}

// The whole model range, -5 km to 86 km: all seven layers, pow() and exp() branches.
void BM_Atmosphere_AtGeometric_Full(benchmark::State& state) { run(state, -5000.0, 86000.0); }
// Where aircraft fly: 0 to 20 km (troposphere and lower stratosphere).
void BM_Atmosphere_AtGeometric_0to20km(benchmark::State& state) { run(state, 0.0, 20000.0); }

BENCHMARK(BM_Atmosphere_AtGeometric_Full);
BENCHMARK(BM_Atmosphere_AtGeometric_0to20km);
}  // namespace
