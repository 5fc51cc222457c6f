// Table lookups (fdm/table.h) with 50 breakpoints per axis, for reference: the cost an
// aerodynamic coefficient table will add to each derivative evaluation.
#include <benchmark/benchmark.h>

#include "input_ring.h"

#include <cmath>
#include <random>
#include <vector>

#include "fdm/table.h"

namespace {
using flightsim::bench::kRing;
using flightsim::bench::uniform_ring;

constexpr std::size_t kN = 50;

std::vector<double> axis(double lo, double hi) {
  std::vector<double> v(kN);
  for (std::size_t i = 0; i < kN; ++i) v[i] = lo + (hi - lo) * static_cast<double>(i) / (kN - 1);
  return v;
}

void BM_Table1D_50(benchmark::State& state) {
  const std::vector<double> x = axis(-0.5, 0.5);
  std::vector<double> y(kN);
  for (std::size_t i = 0; i < kN; ++i) y[i] = std::sin(3.0 * x[i]);
  const fdm::Table1D t(x, y);
  const auto in = uniform_ring(-0.6, 0.6, 5);  // a little clamping at both ends
  std::size_t i = 0;
  for (auto _ : state) {
    double v = t(in[i++ & (kRing - 1)]);
    benchmark::DoNotOptimize(v);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Table2D_50x50(benchmark::State& state) {
  const std::vector<double> x = axis(-0.5, 0.5), y = axis(0.0, 2.0);
  std::vector<double> v(kN * kN);
  for (std::size_t i = 0; i < kN; ++i)
    for (std::size_t j = 0; j < kN; ++j) v[i * kN + j] = std::sin(3.0 * x[i]) * (1.0 + y[j]);
  const fdm::Table2D t(x, y, v);
  const auto ix = uniform_ring(-0.6, 0.6, 6);
  const auto iy = uniform_ring(-0.1, 2.1, 7);
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & (kRing - 1);
    double r = t(ix[k], iy[k]);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_Table1D_50);
BENCHMARK(BM_Table2D_50x50);
}  // namespace
