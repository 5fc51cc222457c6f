// WGS-84 geodetic <-> ECEF (fdm/geodesy.h); ECEF -> geodetic is Zhu's closed form.
#include <benchmark/benchmark.h>

#include "input_ring.h"

#include <numbers>
#include <random>
#include <vector>

#include "fdm/geodesy.h"

namespace {
using flightsim::bench::kRing;
using flightsim::bench::uniform_ring;

constexpr double kPi = std::numbers::pi;

std::vector<fdm::Geodetic> geodetic_ring() {
  const auto lat = uniform_ring(-0.5 * kPi, 0.5 * kPi, 2);
  const auto lon = uniform_ring(-kPi, kPi, 3);
  const auto h = uniform_ring(-500.0, 20000.0, 4);
  std::vector<fdm::Geodetic> g(kRing);
  for (std::size_t i = 0; i < kRing; ++i) g[i] = fdm::Geodetic{lat[i], lon[i], h[i]};
  return g;
}

void BM_Geodesy_ToEcef(benchmark::State& state) {
  const fdm::Ellipsoid e = fdm::Ellipsoid::wgs84();
  const std::vector<fdm::Geodetic> g = geodetic_ring();
  std::size_t i = 0;
  for (auto _ : state) {
    Eigen::Vector3d r = e.to_ecef(g[i++ & (kRing - 1)]);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Geodesy_ToGeodetic_Zhu(benchmark::State& state) {
  const fdm::Ellipsoid e = fdm::Ellipsoid::wgs84();
  std::vector<Eigen::Vector3d> r;
  for (const fdm::Geodetic& g : geodetic_ring()) r.push_back(e.to_ecef(g));
  std::size_t i = 0;
  for (auto _ : state) {
    fdm::Geodetic g = e.to_geodetic(r[i++ & (kRing - 1)]);
    benchmark::DoNotOptimize(g);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Geodesy_DcmNedFromEcef(benchmark::State& state) {
  const std::vector<fdm::Geodetic> g = geodetic_ring();
  std::size_t i = 0;
  for (auto _ : state) {
    const fdm::Geodetic& p = g[i++ & (kRing - 1)];
    Eigen::Matrix3d T = fdm::Ellipsoid::dcm_ned_from_ecef(p.latitude_rad, p.longitude_rad);
    benchmark::DoNotOptimize(T);
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_Geodesy_ToEcef);
BENCHMARK(BM_Geodesy_ToGeodetic_Zhu);
BENCHMARK(BM_Geodesy_DcmNedFromEcef);
}  // namespace
