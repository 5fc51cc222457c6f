// The Robinson R44 (data/aircraft/r44): trim over its envelope and the validation figures
// (hover power and figure of merit, the power bucket, steady autorotation).
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "fdm/piston_engine.h"
#include "fdm/trim.h"
#include "fdm/units.h"
#include "fdm/vehicle_reader.h"
#include "support/refdata.h"

namespace {

using fdm::units::kt_mps;
constexpr double kHp = 745.69987158227022;
constexpr double kFpm = fdm::units::ft_m / 60.0;

std::shared_ptr<const fdm::Vehicle> r44() {
  static const auto v = fdm::load_vehicle(std::string(FLIGHTSIM_DATA_DIR) + "/aircraft/r44/aircraft.xml");
  return v;
}

fdm::Environment in_the_air() {
  fdm::Environment env;
  env.terrain = nullptr;  // out of ground effect, clear of the ground
  return env;
}

fdm::TrimResult level(double tas_mps, double track_deg = 0.0, double climb_mps = 0.0) {
  fdm::TrimTarget t;
  t.tas_mps = tas_mps;
  t.climb_mps = climb_mps;
  t.track_rad = track_deg * fdm::units::deg_rad;
  t.controls.mixture = fdm::PistonEngine::best_power_mixture(1.225);  // leaned as the CLI's trim (ISA sea level)
  return fdm::trim(*r44(), in_the_air(), t);
}

double total_power_W(const fdm::TrimResult& r) { return r.readings.main_rotor_power_W + r.readings.tail_rotor_power_W; }

TEST(R44Trim, HoverOutOfGroundEffectPowerAndFigureOfMerit) {
  // 2400 lb, sea level ISA (refdata: ideal induced power 106 hp; FM 0.6-0.75 puts the main rotor
  // at 140-190 hp). The figure of merit uses the trimmed thrust: T^1.5 / sqrt(2 rho A) / P.
  const fdm::TrimResult h = level(0.0);
  ASSERT_TRUE(h.converged) << h.failure;
  const double p_main = h.readings.main_rotor_power_W;
  EXPECT_GT(p_main, 140.0 * kHp);
  EXPECT_LT(p_main, 190.0 * kHp);
  const double T = h.readings.main_rotor_thrust_N, rho = 1.225, A = M_PI * 5.029 * 5.029;
  const double fm = T * std::sqrt(T / (2.0 * rho * A)) / p_main;
  EXPECT_GT(fm, 0.60);
  EXPECT_LT(fm, 0.75);
  EXPECT_LT(total_power_W(h), 225.0 * kHp);  // the takeoff rating
  EXPECT_NEAR(h.readings.rotor_rpm, 408.0, 0.01);  // the governor's 102 %
}

TEST(R44Trim, PowerRequiredHasItsBucketBetween45And75Knots) {
  double best_kt = -1.0, best_W = INFINITY;
  for (double kt = 0.0; kt <= 110.0; kt += 5.0) {
    const fdm::TrimResult r = level(kt * kt_mps);
    ASSERT_TRUE(r.converged) << kt << " kt: " << r.failure;
    if (total_power_W(r) < best_W) best_W = total_power_W(r), best_kt = kt;
  }
  EXPECT_GE(best_kt, 45.0);
  EXPECT_LE(best_kt, 75.0);
}

TEST(R44Trim, LevelFlightAt110KnotsWithinTheContinuousRating) {
  // The published cruise (refdata cruise_speed 110 kt at 15 US gal/h) within the 205 hp continuous
  // rating: the model needs 183 hp (docs/r44.md has the breakdown), so the bound has the margin of
  // the transmission's and accessories' few percent, which the model leaves out.
  const fdm::TrimResult r = level(110.0 * kt_mps);
  ASSERT_TRUE(r.converged) << r.failure;
  EXPECT_LE(total_power_W(r), 205.0 * kHp);
}

TEST(R44Trim, TrimsToTheNeverExceedSpeed) {
  // Level flight to V_NE (130 kt) needs more than the 225 hp takeoff rating at 130 kt (the
  // derating is a manifold pressure the pilot keeps; the O-540 gives more at full throttle), so
  // V_NE is flown in a descent at the ratings: at 1000 ft/min the power is within 205 hp.
  for (double kt : {120.0, 130.0}) {
    const fdm::TrimResult r = level(kt * kt_mps);
    EXPECT_TRUE(r.converged) << kt << " kt: " << r.failure;
  }
  const fdm::TrimResult d = level(130.0 * kt_mps, 0.0, -1000.0 * kFpm);
  ASSERT_TRUE(d.converged) << d.failure;
  EXPECT_LE(total_power_W(d), 205.0 * kHp);
}

TEST(R44Trim, SidewardRearwardClimbAndDescent) {
  // Sideward either way and rearward up to 30 kt (the R44's sideward and rearward limit is 17 kt
  // of wind for hover control; beyond that the trim must still exist). 20 kt to the right is where
  // the roll attitude changes sign: the fuselage's side force and the inflow model once jumped there.
  for (double track : {90.0, -90.0, 180.0})
    for (double kt : {5.0, 10.0, 17.0, 20.0, 30.0}) {
      const fdm::TrimResult r = level(kt * kt_mps, track);
      EXPECT_TRUE(r.converged) << track << " deg, " << kt << " kt: " << r.failure;
    }
  for (double climb_fpm : {500.0, -500.0}) {
    const fdm::TrimResult r = level(60.0 * kt_mps, 0.0, climb_fpm * kFpm);
    EXPECT_TRUE(r.converged) << climb_fpm << ": " << r.failure;
    EXPECT_NEAR(r.climb_mps, climb_fpm * kFpm, 1e-6);
  }
}

TEST(R44Trim, SteadyAutorotationAt70Knots) {
  // Throttle closed, collective full down: the clutch freewheels, the rotor turns on the air alone,
  // within its power-off limits (refdata: 90-108 %), at the 1200-2200 ft/min.
  fdm::TrimTarget t;
  t.tas_mps = 70.0 * kt_mps;
  t.throttle = 0.0;
  const fdm::TrimResult r = fdm::trim(*r44(), in_the_air(), t);
  ASSERT_TRUE(r.converged) << r.failure;
  EXPECT_GT(r.readings.rotor_rpm, 360.0);
  EXPECT_LT(r.readings.rotor_rpm, 432.0);
  EXPECT_GT(-r.climb_mps, 1200.0 * kFpm);
  EXPECT_LT(-r.climb_mps, 2200.0 * kFpm);
  EXPECT_LT(r.readings.main_rotor_power_W, 0.0);  // the air drives the rotor
}

}  // namespace
