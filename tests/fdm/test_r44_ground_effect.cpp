// The R44's main rotor in ground effect (Cheeseman and Bennett, blade_element.h): a hover just
// clear of the ground against the same hover out of ground effect, and the factor's limits.
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "fdm/blade_element.h"
#include "fdm/piston_engine.h"
#include "fdm/trim.h"
#include "fdm/vehicle_reader.h"
#include "support/refdata.h"

namespace {

constexpr double kHp = 745.69987158227022;
constexpr double kRadius = 5.029, kHubAboveCm = 1.75, kSkidsBelowCm = 1.25;  // aircraft.xml

fdm::TrimResult hover(double cm_height_m, bool ground) {
  static const auto r44 = fdm::load_vehicle(std::string(FLIGHTSIM_DATA_DIR) + "/aircraft/r44/aircraft.xml");
  fdm::Environment env;  // a flat terrain at 0 m
  if (!ground) env.terrain = nullptr;
  fdm::TrimTarget t;
  t.position.height_m = cm_height_m;
  t.tas_mps = 0.0;
  t.climb_mps = 0.0;
  t.controls.mixture = fdm::PistonEngine::best_power_mixture(1.225);
  return fdm::trim(*r44, env, t);
}

TEST(R44GroundEffect, HoverPowerAtSkidHeightFallsByCheesemanAndBennettsRatio) {
  // Skids 10 cm clear: the hub 3.1 m up, z / R = 0.616, (R / 4z)^2 = 0.165. At the same thrust the
  // induced power falls by that fraction and the profile power (a function of the thrust) stays:
  // P_OGE - P_IGE = (R / 4z)^2 kappa T sqrt(T / (2 rho A)). 2 %: the two trims' thrusts differ by
  // the attitudes (the tail rotor's thrust falls with the torque), well below 0.5 %, and the hub's
  // height by the pitch attitude's few centimetres (1 % of (R / 4z)^2 per 1.5 cm).
  const double cm = kSkidsBelowCm + 0.10;
  const fdm::TrimResult oge = hover(cm, false), ige = hover(cm, true);
  ASSERT_TRUE(oge.converged) << oge.failure;
  ASSERT_TRUE(ige.converged) << ige.failure;
  const double T = oge.readings.main_rotor_thrust_N, rho = 1.225, A = M_PI * kRadius * kRadius;
  const double induced_oge = 1.15 * T * std::sqrt(T / (2.0 * rho * A));  // kappa 1.15 (aircraft.xml)
  const double g = std::pow(kRadius / (4.0 * (cm + kHubAboveCm)), 2.0);
  const double drop = oge.readings.main_rotor_power_W - ige.readings.main_rotor_power_W;
  EXPECT_NEAR(drop, g * induced_oge, 0.02 * g * induced_oge)
      << "OGE " << oge.readings.main_rotor_power_W / kHp << " hp, IGE " << ige.readings.main_rotor_power_W / kHp << " hp";
  EXPECT_LT(ige.controls.collective, oge.controls.collective);  // less pitch for the same thrust
}

TEST(R44GroundEffect, FadesWithHeightAndSpeed) {
  using fdm::rotor::ground_effect_factor;
  // Hover: 1 - (R / 4z)^2; none above 8 R or without ground (infinite or NaN height).
  EXPECT_DOUBLE_EQ(ground_effect_factor(1.0, 0.0, 0.03), 1.0 - 1.0 / 16.0);
  EXPECT_EQ(ground_effect_factor(8.0, 0.0, 0.03), 1.0);
  EXPECT_EQ(ground_effect_factor(std::numeric_limits<double>::infinity(), 0.0, 0.03), 1.0);
  EXPECT_EQ(ground_effect_factor(std::nan(""), 0.0, 0.03), 1.0);
  // Edgewise speed sweeps the wake back: at mu = 2 lambda_0 a fifth of the hover effect is left.
  EXPECT_NEAR(1.0 - ground_effect_factor(1.0, 0.06, 0.03), (1.0 / 16.0) / 5.0, 1e-15);
  // Held at z = R / 2 below (the image model's singularity at R / 4), and none without downwash.
  EXPECT_EQ(ground_effect_factor(0.1, 0.0, 0.03), ground_effect_factor(0.5, 0.0, 0.03));
  EXPECT_EQ(ground_effect_factor(1.0, 0.0, -0.01), 1.0);
  // Out of ground effect the in-flight hover is unchanged: 200 m up over the terrain.
  const fdm::TrimResult high = hover(200.0, true), free_air = hover(200.0, false);
  ASSERT_TRUE(high.converged && free_air.converged);
  EXPECT_EQ(high.readings.main_rotor_power_W, free_air.readings.main_rotor_power_W);
}

}  // namespace
