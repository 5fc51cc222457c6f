// Piston engine (fdm/piston_engine.h), spec 2.8.1, with the JSBSim IO-320 parameters of the Cessna
// 172P from ../shared/refdata/c172/jsbsim_c172p/engine_eng_io320.csv.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "fdm/atmosphere.h"
#include "fdm/piston_engine.h"
#include "support/c172_propulsion.h"
#include "support/refdata.h"

namespace {

using fdm::Magnetos;
using fdm::PistonEngine;
using fdm::PistonEngineInputs;
using flightsim::test::CsvTable;

constexpr double kPi = std::numbers::pi;
constexpr double kHp_W = 745.69987158227022;  // 550 ft lbf/s
constexpr double kInHg_Pa = 3386.389;
constexpr double kLb_kg = 0.45359237;                  // exact
constexpr double kAvgasLbPerUsGal = 6.0;               // the usual planning figure (JSBSim's FuelDensity too)
using flightsim::test::rad_s;

struct Io320 {
  fdm::PistonEngineParameters parameters() const { return flightsim::test::io320_parameters(); }
};

const fdm::Atmosphere kIsa;
// Not a namespace-scope constant: the atmosphere's layer table is initialized dynamically in another TU.
const fdm::AtmosphereState& sea_level() {
  static const fdm::AtmosphereState s = fdm::Atmosphere().at_geometric(0.0);
  return s;
}

PistonEngineInputs full_throttle_best_power(const fdm::AtmosphereState& air) {
  PistonEngineInputs in;
  in.throttle = 1.0;
  in.mixture = PistonEngine::best_power_mixture(air.density_kg_m3);
  in.running = true;
  return in;
}

// The spec's equations written out again, for a 2700 rpm engine, best-power mixture (F_p = 1).
// (2.214) at full throttle, as corrected in piston_engine.h for part throttle.
double spec_map_Pa(const fdm::PistonEngineParameters& p, double throttle, double rpm, double ambient_Pa) {
  const double full = std::min(ambient_Pa + (156.9411 - 158.8034) * rpm, p.max_manifold_pressure_Pa);
  const double closed = p.min_manifold_pressure_Pa * ambient_Pa / fdm::Atmosphere::kSeaLevelPressure_Pa;
  return closed + (full - closed) * throttle;
}
double spec_net_power_W(const fdm::PistonEngineParameters& p, double map_Pa, double rpm) {
  const double ps = p.max_power_W * map_Pa * (7.198759595625e-9 * rpm - 1.84583579375e-6);  // (2.216)
  return ps - p.max_power_W * 2.58125e-4 * rpm * rpm / 2700.0;                              // (2.217), (2.218)
}

TEST(PistonEngine, ManifoldPressure) {
  const auto p = Io320().parameters();
  const PistonEngine e(p);
  // Full throttle, 2700 rpm, sea level: 1.86 Pa per rpm below ambient, 28.44 inHg, inside the clamp.
  const double map = e.manifold_pressure_Pa(1.0, rad_s(2700.0), sea_level().pressure_Pa);
  EXPECT_NEAR(map, sea_level().pressure_Pa - (158.8034 - 156.9411) * 2700.0, 1e-6);
  EXPECT_GT(map, p.min_manifold_pressure_Pa);
  EXPECT_LT(map, p.max_manifold_pressure_Pa);
  EXPECT_NEAR(map / sea_level().pressure_Pa, 1.0, 0.05);
  // At low rpm full throttle would exceed the 28.5 inHg maximum.
  EXPECT_EQ(e.manifold_pressure_Pa(1.0, rad_s(800.0), sea_level().pressure_Pa), p.max_manifold_pressure_Pa);
  // Closed throttle: the minimum (idle) MAP at sea level, whatever the speed, scaled with the
  // ambient pressure aloft; part throttle linear in the lever between closed and full.
  EXPECT_NEAR(e.manifold_pressure_Pa(0.0, rad_s(2700.0), sea_level().pressure_Pa), p.min_manifold_pressure_Pa, 1e-9);
  EXPECT_NEAR(e.manifold_pressure_Pa(0.0, rad_s(550.0), sea_level().pressure_Pa), p.min_manifold_pressure_Pa, 1e-9);
  const fdm::AtmosphereState aloft = fdm::Atmosphere().at_geometric(3000.0);
  EXPECT_NEAR(e.manifold_pressure_Pa(0.0, rad_s(2300.0), aloft.pressure_Pa),
              p.min_manifold_pressure_Pa * aloft.pressure_Pa / sea_level().pressure_Pa, 1e-9);
  const double half = e.manifold_pressure_Pa(0.5, rad_s(2300.0), sea_level().pressure_Pa);
  EXPECT_NEAR(half, spec_map_Pa(p, 0.5, 2300.0, sea_level().pressure_Pa), 1e-9);
  // A cruise setting: about 20 inHg (67.7 kPa) at 2300 rpm lies well inside the lever's travel.
  EXPECT_GT(half, 0.55 * sea_level().pressure_Pa);
  EXPECT_LT(half, 0.75 * sea_level().pressure_Pa);
}

TEST(PistonEngine, RatedPowerAtSeaLevel) {
  const auto p = Io320().parameters();
  const PistonEngine e(p);
  const auto o = e.evaluate(full_throttle_best_power(sea_level()), rad_s(2700.0), sea_level());
  EXPECT_NEAR(o.fuel_air_ratio, PistonEngine::kBestPowerFar, 1e-12);
  EXPECT_NEAR(o.power_factor, 1.0, 1e-12);
  // The spec's rounded constants give 0.997 P_max: the full-throttle MAP is 5 % below ambient (2.214) and
  // (2.216), (2.217) do not quite make up for it. 3 % allows that and the rounding of the constants.
  EXPECT_NEAR(o.net_power_W / (160.0 * kHp_W), 1.0, 0.03);
  EXPECT_NEAR(o.net_power_W, spec_net_power_W(p, o.manifold_pressure_Pa, 2700.0), 1e-9 * p.max_power_W);
  EXPECT_NEAR(o.shaft_torque_Nm, o.net_power_W / rad_s(2700.0), 1e-9 * std::abs(o.shaft_torque_Nm));
}

TEST(PistonEngine, PowerFallsWithAltitudeAsTheEquationsPredict) {
  const auto p = Io320().parameters();
  const PistonEngine e(p);
  const double p0 = e.evaluate(full_throttle_best_power(sea_level()), rad_s(2700.0), sea_level()).net_power_W;
  double last = p0;
  for (double h : {500.0, 1000.0, 2000.0, 3000.0, 4000.0}) {
    const auto air = kIsa.at_geometric(h);
    const auto o = e.evaluate(full_throttle_best_power(air), rad_s(2700.0), air);
    const double expected = spec_net_power_W(p, spec_map_Pa(p, 1.0, 2700.0, air.pressure_Pa), 2700.0);
    EXPECT_NEAR(o.net_power_W, expected, 1e-9 * p.max_power_W) << h;
    EXPECT_LT(o.net_power_W, last) << h;
    // Faster than the density ratio: the friction (2.217) does not fall with altitude.
    EXPECT_LT(o.net_power_W / p0, air.density_kg_m3 / sea_level().density_kg_m3) << h;
    last = o.net_power_W;
  }
}

TEST(PistonEngine, FuelFlow) {
  const auto p = Io320().parameters();
  const PistonEngine e(p);
  // At the best-power mixture the fuel flow is BSFC times the power, by construction.
  const auto best = e.evaluate(full_throttle_best_power(sea_level()), rad_s(2700.0), sea_level());
  EXPECT_NEAR(best.fuel_flow_kg_s, p.bsfc_kg_per_J * best.net_power_W, 1e-12);
  // 75 % power at 2500 rpm, sea level, full rich (throttle found by bisection).
  PistonEngineInputs in;
  in.mixture = 1.0;
  in.running = true;
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    in.throttle = 0.5 * (lo + hi);
    (e.evaluate(in, rad_s(2500.0), sea_level()).net_power_W < 0.75 * p.max_power_W ? lo : hi) = in.throttle;
  }
  const auto o = e.evaluate(in, rad_s(2500.0), sea_level());
  ASSERT_NEAR(o.net_power_W / p.max_power_W, 0.75, 1e-6);
  const double gph = o.fuel_flow_kg_s * 3600.0 / kLb_kg / kAvgasLbPerUsGal;
  std::printf("fuel flow at 75 %% power, 2500 rpm, full rich, sea level: %.2f US gal/h\n", gph);
  // Published 75 % cruise fuel flows of the 160 hp O/IO-320 are 8-9 US gal/h; 0.5 gal/h either side for
  // the mixture and altitude they are quoted at. Leaned to best power, 0.32 lb/(hp h) would give
  // 0.32 * 120 / 6 = 6.4 gal/h, below that: JSBSim's FGPiston reads its <bsfc> as an indicated SFC.
  // Full rich (FAR 0.1, 28 % richer than best power) is how the model gets into the published band.
  EXPECT_GE(gph, 7.5);
  EXPECT_LE(gph, 9.5);
}

TEST(PistonEngine, MixtureCutOffStopsPowerAndFuel) {
  const PistonEngine e(Io320().parameters());
  PistonEngineInputs in = full_throttle_best_power(sea_level());
  in.mixture = 0.0;
  const auto o = e.evaluate(in, rad_s(2400.0), sea_level());
  EXPECT_EQ(o.fuel_air_ratio, 0.0);
  EXPECT_EQ(o.power_factor, 0.0);
  EXPECT_EQ(o.fuel_flow_kg_s, 0.0);
  EXPECT_LT(o.net_power_W, 0.0);  // only the friction is left
  EXPECT_LT(o.shaft_torque_Nm, 0.0);
  in.running = false;
  EXPECT_NEAR(e.evaluate(in, rad_s(2400.0), sea_level()).net_power_W, o.net_power_W, 1e-9);
}

TEST(PistonEngine, PowerFactor) {
  EXPECT_EQ(PistonEngine::power_factor(PistonEngine::kBestPowerFar), 1.0);
  EXPECT_EQ(PistonEngine::power_factor(PistonEngine::kLeanLimitFar), 0.0);
  EXPECT_EQ(PistonEngine::power_factor(PistonEngine::kRichLimitFar), 0.0);
  EXPECT_EQ(PistonEngine::power_factor(0.0), 0.0);
  EXPECT_EQ(PistonEngine::power_factor(0.3), 0.0);
  double last = 0.0;
  for (double far = 0.050; far <= PistonEngine::kBestPowerFar; far += 0.0005) {
    EXPECT_GE(PistonEngine::power_factor(far), last) << far;
    last = PistonEngine::power_factor(far);
  }
  last = 1.0;
  for (double far = PistonEngine::kBestPowerFar; far <= 0.13; far += 0.0005) {
    EXPECT_LE(PistonEngine::power_factor(far), last + 1e-15) << far;
    last = PistonEngine::power_factor(far);
  }
  // The shape against JSBSim's Mixture_Efficiency_Correlation (FGPiston.cpp), as the header claims.
  const std::vector<std::pair<double, double>> jsbsim{
      {0.05137, 0.00862}, {0.05179, 0.21552}, {0.05430, 0.48276}, {0.05842, 0.70690}, {0.06312, 0.83621},
      {0.06942, 0.93103}, {0.07786, 1.00000}, {0.08845, 1.00000}, {0.09270, 0.98276}, {0.10120, 0.93103},
      {0.11455, 0.72414}, {0.12158, 0.45690}, {0.12435, 0.23276}};
  for (const auto& [far, eta] : jsbsim) {
    if (far > PistonEngine::kLeanLimitFar + 0.002 && far < PistonEngine::kRichLimitFar - 0.01) {
      EXPECT_NEAR(PistonEngine::power_factor(far), eta, 0.1) << far;
    }
  }
  // Stoichiometric, about peak EGT.
  EXPECT_NEAR(PistonEngine::power_factor(1.0 / 15.0), 0.97, 0.01);
}

TEST(PistonEngine, MagnetosRunningAndStarter) {
  const auto p = Io320().parameters();
  const PistonEngine e(p);
  const double w = rad_s(2300.0);
  PistonEngineInputs in = full_throttle_best_power(sea_level());
  const auto both = e.evaluate(in, w, sea_level());
  in.running = false;
  const auto stopped = e.evaluate(in, w, sea_level());
  EXPECT_LT(stopped.shaft_torque_Nm, 0.0);
  EXPECT_EQ(stopped.fuel_flow_kg_s, 0.0);
  const double combustion_Nm = both.shaft_torque_Nm - stopped.shaft_torque_Nm;
  in.running = true;
  for (Magnetos m : {Magnetos::Left, Magnetos::Right}) {
    in.magnetos = m;
    const auto one = e.evaluate(in, w, sea_level());
    EXPECT_NEAR(one.shaft_torque_Nm - stopped.shaft_torque_Nm, (1.0 - p.single_magneto_loss) * combustion_Nm, 1e-9);
    EXPECT_EQ(one.fuel_flow_kg_s, both.fuel_flow_kg_s);  // the air and fuel still flow
  }
  in.magnetos = Magnetos::Off;
  EXPECT_EQ(e.evaluate(in, w, sea_level()).shaft_torque_Nm, stopped.shaft_torque_Nm);
  // Friction opposes rotation either way, and vanishes at rest.
  in.running = false;
  EXPECT_EQ(e.evaluate(in, 0.0, sea_level()).shaft_torque_Nm, 0.0);
  EXPECT_GT(e.evaluate(in, -w, sea_level()).shaft_torque_Nm, 0.0);
  // Starter: stall torque at rest, linearly down to zero at its free speed.
  in.starter = true;
  EXPECT_EQ(e.evaluate(in, 0.0, sea_level()).shaft_torque_Nm, p.starter_stall_torque_Nm);
  const double half = 0.5 * p.starter_free_omega_rad_s;
  in.starter = false;
  const double friction_half = e.evaluate(in, half, sea_level()).shaft_torque_Nm;
  in.starter = true;
  EXPECT_NEAR(e.evaluate(in, half, sea_level()).shaft_torque_Nm - friction_half, 0.5 * p.starter_stall_torque_Nm, 1e-9);
  EXPECT_LT(e.evaluate(in, 2.0 * p.starter_free_omega_rad_s, sea_level()).shaft_torque_Nm, 0.0);
  auto bad = p;
  bad.max_manifold_pressure_Pa = 0.5 * bad.min_manifold_pressure_Pa;
  EXPECT_THROW(PistonEngine{bad}, std::invalid_argument);
}

TEST(PistonEngine, NoNaNOnAGrid) {
  const PistonEngine e(Io320().parameters());
  int cases = 0;
  for (double h = -500.0; h <= 12000.0; h += 500.0) {
    const auto air = kIsa.at_geometric(h);
    for (double rpm = 0.0; rpm <= 3000.0; rpm += 100.0)
      for (double throttle = 0.0; throttle <= 1.0; throttle += 0.125)
        for (double mixture = 0.0; mixture <= 1.0; mixture += 0.125)
          for (bool running : {false, true}) {
            PistonEngineInputs in;
            in.throttle = throttle;
            in.mixture = mixture;
            in.running = running;
            in.starter = rpm < 1200.0;
            const auto o = e.evaluate(in, rad_s(rpm), air);
            ASSERT_TRUE(std::isfinite(o.manifold_pressure_Pa) && std::isfinite(o.fuel_air_ratio) &&
                        std::isfinite(o.power_factor) && std::isfinite(o.net_power_W) &&
                        std::isfinite(o.shaft_torque_Nm) && std::isfinite(o.fuel_flow_kg_s))
                << h << " m, " << rpm << " rpm, throttle " << throttle << ", mixture " << mixture;
            ASSERT_GE(o.fuel_flow_kg_s, 0.0);
            ASSERT_LE(o.net_power_W, 1.1 * e.parameters().max_power_W);
            ++cases;
          }
  }
  EXPECT_GT(cases, 100000);
}

}  // namespace
