// A step's later stages find their position and air near the step's start (fdm/step_neighbourhood.h):
// the expansion against the exact forms, Zhu's inversion and US76, within the second-order bounds
// the header derives; and the derivative a stage gets from it against the exact one.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <string>

#include "fdm/atmosphere.h"
#include "fdm/flight_conditions.h"
#include "fdm/scenario.h"
#include "fdm/simulation.h"
#include "fdm/step_neighbourhood.h"
#include "fdm/vehicle_reader.h"

namespace {

using fdm::AtmosphereState;

constexpr std::array<double AtmosphereState::*, 6> kFields{
    &AtmosphereState::temperature_K,          &AtmosphereState::pressure_Pa,
    &AtmosphereState::density_kg_m3,          &AtmosphereState::speed_of_sound_mps,
    &AtmosphereState::dynamic_viscosity_Pa_s, &AtmosphereState::kinematic_viscosity_m2_s};

constexpr std::array<double, 12> kHeights_m{-500.0, 0.0, 1500.0, 3000.0, 8000.0, 10990.0,
                                            15000.0, 25000.0, 40000.0, 55000.0, 70000.0, 85000.0};
constexpr std::array<double, 3> kIsaOffsets_K{0.0, 15.0, -20.0};

// The gradient of each quantity against the central difference over +-1 m. The difference's own
// error is f''' dz^2 / 6, relative to f' (dz / H)^2 / 6 with the scale heights H above 5 km:
// below 7e-9; its rounding eps f / (2 dz), relative eps H, about 2e-12. So 1e-7 relative (to the
// gradient, or for a quantity constant in its layer to the quantity over 10 km) is 15 times the
// difference's worst error and fails on any wrong term (the smallest, the viscosity's Sutherland
// factor, is 20 % of its gradient).
TEST(StepNeighbourhood, TheAtmospheresGradientIsItsCentralDifference) {
  for (double dt : kIsaOffsets_K) {
    const fdm::Atmosphere atm(dt);
    for (double z : kHeights_m) {
      const AtmosphereState s = atm.at_geometric(z), up = atm.at_geometric(z + 1.0), down = atm.at_geometric(z - 1.0);
      const AtmosphereState g = atm.vertical_gradient_at(s, z);
      for (auto f : kFields) {
        const double diff = 0.5 * (up.*f - down.*f);
        EXPECT_NEAR(g.*f, diff, 1e-7 * (std::abs(diff) + std::abs(s.*f) / 1e4)) << "z " << z << " m, ISA " << dt << " K";
      }
    }
  }
}

TEST(StepNeighbourhood, AboveTheAtmospheresTopThereIsNoGradient) {
  const fdm::Atmosphere atm;
  const AtmosphereState g = atm.vertical_gradient_at(atm.at_geometric(90000.0), 90000.0);
  for (auto f : kFields) EXPECT_EQ(g.*f, 0.0);
}

fdm::FlightConditions conditions_at(const Eigen::Vector3d& pos_ecef_m, const fdm::Environment& env) {
  fdm::RigidBodyState s;
  s.pos_ecef_m = pos_ecef_m;
  return fdm::flight_conditions(s, env);
}

// The ellipsoid's smallest radius of curvature, the meridian's at the equator, a (1 - e^2).
constexpr double kMinRadius_m = 6335439.0;

// Points a step's travel away (0.5 m: 100 m/s for 5 ms; 15 m: over three times the NASA check
// cases' cannonballs, 431 m/s for 0.01 s) in random directions, against Zhu's inversion. The
// bounds are the header's second-order terms: the height d^2 / 2 M; the trig (d / (M cos lat))^2,
// which bounds (d / r)^2 with r the distance from the axis, and at most 2e-12 since beyond 1e-6
// of r the position is found exactly ((d / r)^2 from the longitude, half that from the sines, and
// the latitude's smaller still); each with Zhu's own rounding at ECEF coordinates of 6.4e6 m, a
// few 1e-9 m in height and 1e-15 in the trig, as floor.
TEST(StepNeighbourhood, APositionWithinAStepIsZhusToSecondOrder) {
  const fdm::Environment env;
  const fdm::Ellipsoid& e = env.earth.ellipsoid;
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  const std::array<fdm::Geodetic, 6> starts{{{0.82, 0.14, 500.0},
                                             {0.0, 0.0, 3000.0},
                                             {-0.58, 2.64, 10.0},
                                             {1.05, -2.1, 30000.0},
                                             {1.5706, 0.8, 1000.0},  // 89.99 deg: exact there
                                             {M_PI / 2, 0.0, 200.0}}};
  for (const fdm::Geodetic& g0 : starts) {
    const Eigen::Vector3d p0 = e.to_ecef(g0);
    const fdm::StepNeighbourhood near(conditions_at(p0, env), env);
    for (double d : {0.5, 15.0}) {
      for (int k = 0; k < 50; ++k) {
        const Eigen::Vector3d dir = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
        const Eigen::Vector3d p = p0 + d * dir;
        const fdm::GeodeticTrig got = near.position_at(p), want = e.to_geodetic_trig(p);
        EXPECT_NEAR(got.height_m, want.height_m, d * d / (2.0 * kMinRadius_m) + 5e-9);
        const double angle = d / (kMinRadius_m * std::max(std::cos(g0.latitude_rad), 1e-300));
        const double trig_tol = std::min(angle * angle, 2e-12) + 1e-15;
        EXPECT_NEAR(got.sin_lat, want.sin_lat, trig_tol);
        EXPECT_NEAR(got.cos_lat, want.cos_lat, trig_tol);
        EXPECT_NEAR(got.sin_lon, want.sin_lon, trig_tol);
        EXPECT_NEAR(got.cos_lon, want.cos_lon, trig_tol);
      }
    }
  }
}

// Near a pole the expansion gives way to the exact form: the same numbers as Zhu's.
TEST(StepNeighbourhood, NearAPoleThePositionIsZhusExactly) {
  const fdm::Environment env;
  const fdm::Ellipsoid& e = env.earth.ellipsoid;
  const Eigen::Vector3d p0 = e.to_ecef({M_PI / 2 - 1e-5, 0.3, 500.0});
  const fdm::StepNeighbourhood near(conditions_at(p0, env), env);
  const Eigen::Vector3d p = p0 + Eigen::Vector3d(0.3, -0.4, 0.1);
  const fdm::GeodeticTrig got = near.position_at(p), want = e.to_geodetic_trig(p);
  EXPECT_EQ(got.height_m, want.height_m);
  EXPECT_EQ(got.sin_lon, want.sin_lon);
  EXPECT_EQ(got.cos_lat, want.cos_lat);
}

// The air a step's climb away, against US76. The relative error is the second derivative's,
// at most (dz / H)^2 / 2 relative with H above 5 km (the density's scale height is 5.5 km at the
// 187 K of 86 km, 8.4 km at sea level): (dz / 5 km)^2 bounds it with room, and every quantity's
// relative second derivative is of the order 1 / H^2 or smaller. Floor: 1e-15 rounding.
TEST(StepNeighbourhood, TheAirWithinAStepIsUs76ToSecondOrder) {
  for (double dt : kIsaOffsets_K) {
    const fdm::Atmosphere atm(dt);
    fdm::Environment env;
    env.atmosphere = atm;
    for (double z0 : kHeights_m) {
      const fdm::Geodetic g0{0.8, 0.1, z0};
      const fdm::StepNeighbourhood near(conditions_at(env.earth.ellipsoid.to_ecef(g0), env), env);
      for (double dz : {-15.0, -0.5, 0.5, 15.0}) {
        const AtmosphereState got = near.air_at(z0 + dz), want = atm.at_geometric(z0 + dz);
        for (auto f : kFields)
          EXPECT_NEAR(got.*f, want.*f, std::abs(want.*f) * ((dz / 5000.0) * (dz / 5000.0) + 1e-15))
              << "z " << z0 << " + " << dz << " m, ISA " << dt << " K";
      }
    }
  }
}

// Across the tropopause within a step the expansion keeps the troposphere's lapse beyond it: the
// temperature is off by the change of lapse, 6.5e-3 K/m, times the part of the climb beyond.
TEST(StepNeighbourhood, AcrossTheTropopauseTheTemperatureMissesOnlyTheLapsesChange) {
  const fdm::Environment env;
  const double base_m = fdm::Atmosphere::geometric_from_geopotential(11000.0);
  const double z0 = base_m - 0.2, z1 = base_m + 0.3;
  const fdm::StepNeighbourhood near(conditions_at(env.earth.ellipsoid.to_ecef({0.8, 0.1, z0}), env), env);
  const double miss_K = near.air_at(z1).temperature_K - env.atmosphere.at_geometric(z1).temperature_K;
  EXPECT_LT(miss_K, 0.0);  // the troposphere's lapse cools on beyond the base
  EXPECT_NEAR(miss_K, -6.5e-3 * 0.3, 1e-5);  // dH/dz = 0.9965 there; rounding far below
}

// What a stage gets: the derivative near the step's start against the exact one, at the C172's
// and the R44's stage states of a step. The position is off by 2e-8 m and the air by 2e-9
// relative (the bounds above), which move the forces by the same relative order: 1e-8 of the
// accelerations plus g (what the forces balance; for the angular ones 1 rad/s^2) bounds it with
// room (seen: 1e-11), and a wrong frame or a missing term fails it by orders of magnitude (the air
// taken at the start's height in the C172's climb: 2e-5).
void expect_stages_near_the_exact(const std::string& scenario_file) {
  const fdm::Scenario sc = fdm::load_scenario(std::string(FLIGHTSIM_DATA_DIR) + scenario_file);
  fdm::Simulation sim(fdm::load_vehicle(sc.vehicle_file), sc.environment(), sc.initial, sc.step_s);
  for (int i = 0; i < 20; ++i) sim.step(sc.controls);
  const fdm::RigidBodyState s = sim.state();
  const fdm::StepNeighbourhood near(sim.conditions(sc.controls), sim.environment());
  const auto k1 = sim.derivative(s, sc.controls);
  for (double fraction : {0.5, 1.0}) {
    const fdm::RigidBodyState stage = fdm::advance(s, k1, fraction * sim.step_s());
    const auto exact = sim.derivative(stage, sc.controls), got = sim.derivative(stage, sc.controls, near);
    const double tol_mps2 = 1e-8 * (exact.vel_body_dot.norm() + 9.81);
    EXPECT_LT((got.vel_body_dot - exact.vel_body_dot).norm(), tol_mps2) << scenario_file;
    EXPECT_LT((got.omega_body_dot - exact.omega_body_dot).norm(), 1e-8 * (exact.omega_body_dot.norm() + 1.0));
    EXPECT_EQ(got.pos_ecef_dot, exact.pos_ecef_dot);  // the attitude and velocity's alone
  }
}

// Climbing and descending, so that the air changes along the step (a level cruise's stages are
// at its start's height to a tenth of a millimetre, where the air's gradient would go unseen).
TEST(StepNeighbourhood, TheC172sStagesAreTheExactOnesToTheExpansionsOrder) {
  expect_stages_near_the_exact("/scenarios/c172/climb.xml");
  expect_stages_near_the_exact("/scenarios/c172/glide.xml");
  expect_stages_near_the_exact("/scenarios/c172/runway.xml");
}
TEST(StepNeighbourhood, TheR44sStagesAreTheExactOnesToTheExpansionsOrder) {
  expect_stages_near_the_exact("/scenarios/r44/cruise.xml");
  expect_stages_near_the_exact("/scenarios/r44/autorotation.xml");
}

}  // namespace
