#pragma once
// Benchmark inputs: a ring of pseudo-random values cycled through, so nothing is constant-folded
// and branches see a realistic spread.
#include <cstddef>
#include <random>
#include <vector>

namespace flightsim::bench {

inline constexpr std::size_t kRing = 1024;  // a power of two: index with i & (kRing - 1)

inline std::vector<double> uniform_ring(double lo, double hi, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> d(lo, hi);
  std::vector<double> v(kRing);
  for (double& x : v) x = d(rng);
  return v;
}

}  // namespace flightsim::bench
