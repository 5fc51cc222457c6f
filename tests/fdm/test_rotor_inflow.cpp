// Induced velocity (spec 2.63-2.94): the momentum-theory limits, continuity through the regions,
// and robustness (no NaN at hover, at zero thrust, in vertical descent).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "fdm/blade_element.h"
#include "fdm/induced_velocity.h"

namespace fdm::rotor {
namespace {

constexpr double kCt = 0.0025;  // the R44's hover thrust coefficient (refdata: 0.00247)

TEST(RotorInflow, HoverIsSqrtOfHalfTheThrustCoefficient) {
  // (2.76); dimensional: v_i = sqrt(T / (2 rho A)) (2.70), to 0.1 % as the issue asks.
  const double lh = std::sqrt(kCt / 2.0);
  EXPECT_NEAR(uniform_inflow(kCt, 0.0, 0.0), lh, 1e-3 * lh);
  EXPECT_NEAR(forward_flight_inflow(kCt, 0.0, 0.0), lh, 1e-3 * lh);
  const double T = 10676.0, rho = 1.225, A = 79.46, tip = 214.9;
  const double ct = T / (rho * A * tip * tip);
  EXPECT_NEAR(uniform_inflow(ct, 0.0, 0.0) * tip, std::sqrt(T / (2.0 * rho * A)), 1e-3 * 7.41);
}

TEST(RotorInflow, HoverThroughTheCoupledThrustSolution) {
  // The blade element thrust and the inflow solved together agree with (2.76) at the solution.
  BladeParameters b;
  b.solidity = 0.032;
  b.twist_rad = -0.1;
  BladeInputs in;
  in.theta_0_rad = 0.15;
  const ThrustInflow ti = solve_thrust_and_inflow(b, in);
  ASSERT_GT(ti.thrust_coefficient, 0.0);
  EXPECT_NEAR(ti.lambda_0, std::sqrt(ti.thrust_coefficient / 2.0), 1e-3 * ti.lambda_0);
  in.lambda_0 = ti.lambda_0;
  EXPECT_NEAR(thrust_coefficient(b, in), ti.thrust_coefficient, 1e-9);
}

TEST(RotorInflow, ZeroAndNegativeThrust) {
  EXPECT_EQ(uniform_inflow(0.0, 0.0, 0.0), 0.0);
  EXPECT_EQ(uniform_inflow(0.0, 0.1, 0.05), 0.0);
  // Mirror image: reversed thrust in the reversed axial flow.
  EXPECT_DOUBLE_EQ(uniform_inflow(-kCt, 0.05, 0.01), -uniform_inflow(kCt, 0.05, -0.01));
}

TEST(RotorInflow, ClimbFollowsMomentumTheory) {
  // (2.78) with mu_C = -mu_z; at a fast climb lambda_i -> lambda_h^2 / mu_C.
  const double lh = std::sqrt(kCt / 2.0);
  for (double mu_c : {0.0, 0.01, 0.03, 0.1}) {
    const double expected = -mu_c / 2.0 + std::sqrt(mu_c * mu_c / 4.0 + lh * lh);
    EXPECT_NEAR(uniform_inflow(kCt, 0.0, -mu_c), expected, 1e-9) << mu_c;
  }
}

TEST(RotorInflow, VortexRingAndWindmillBrakeAreYoungAndMomentum) {
  const double lh = std::sqrt(kCt / 2.0);
  EXPECT_NEAR(axial_inflow(kCt, 1.0 * lh), 2.0 * lh, 1e-12);   // (2.80)
  EXPECT_NEAR(axial_inflow(kCt, 1.75 * lh), 1.75 * lh, 1e-12);  // (2.81): 7 - 5.25
  const double mu_d = 3.0 * lh;                                  // (2.79)
  EXPECT_NEAR(axial_inflow(kCt, mu_d), mu_d / 2.0 - std::sqrt(mu_d * mu_d / 4.0 - lh * lh), 1e-12);
}

TEST(RotorInflow, AxialPiecesMeetAtTheirBoundaries) {
  // Hover (1), 1.5 lambda_h (2.5), 2 lambda_h (1): the left and right limits agree, to the
  // slope times the step (3 e) at the first two and to (2.79)'s square-root corner at the third,
  // sqrt(2 lambda_h e) = 2.7e-7 for e = 1e-12.
  const double lh = std::sqrt(kCt / 2.0), e = 1e-12;
  for (double x : {0.0, 1.5}) EXPECT_NEAR(axial_inflow(kCt, x * lh - e), axial_inflow(kCt, x * lh + e), 1e-11) << x;
  EXPECT_NEAR(axial_inflow(kCt, 2.0 * lh - e), axial_inflow(kCt, 2.0 * lh + e), 5e-7);
}

// The largest change between neighbouring samples of a sweep. The pieces' slopes are bounded by
// 3 (2.81) except at the start of the windmill brake state, where (2.79) has a square-root
// corner: a step d there changes lambda by about sqrt(2 lambda_h d). With d = 1e-5 lambda_h that
// is 0.0045 lambda_h; a jump (a switch between roots) would be of order lambda_h.
double largest_step(double mu_x_from, double mu_x_to, double mu_z_from, double mu_z_to) {
  constexpr int kSamples = 200000;
  double prev = uniform_inflow(kCt, mu_x_from, mu_z_from), worst = 0.0;
  for (int i = 1; i <= kSamples; ++i) {
    const double t = static_cast<double>(i) / kSamples;
    const double v = uniform_inflow(kCt, mu_x_from + t * (mu_x_to - mu_x_from), mu_z_from + t * (mu_z_to - mu_z_from));
    EXPECT_TRUE(std::isfinite(v));
    worst = std::max(worst, std::abs(v - prev));
    prev = v;
  }
  return worst;
}

TEST(RotorInflow, ContinuousThroughClimbHoverVortexRingAndWindmill) {
  const double lh = std::sqrt(kCt / 2.0);
  // Axial: from a climb at 2 lambda_h to a descent at 2 lambda_h (steps of 2e-5 lambda_h).
  EXPECT_LT(largest_step(0.0, 0.0, -2.0 * lh, 2.0 * lh), 0.01 * lh);
  // Then on into the windmill brake state.
  EXPECT_LT(largest_step(0.0, 0.0, 2.0 * lh, 4.0 * lh), 0.01 * lh);
}

TEST(RotorInflow, ContinuousFromHoverToForwardFlightInDescent) {
  // Edgewise speed from 0 to 4 lambda_h at descents in the vortex ring and windmill brake states:
  // the blend into (2.90) has no jump.
  const double lh = std::sqrt(kCt / 2.0);
  for (double descent : {-0.5, 0.5, 1.0, 1.5, 1.9, 3.0})
    EXPECT_LT(largest_step(0.0, 4.0 * lh, descent * lh, descent * lh), 0.01 * lh) << descent;
}

TEST(RotorInflow, ContinuousFromClimbToDescentAtEveryEdgewiseSpeed) {
  // Through mu_z = 0 where the vortex ring model starts, at edgewise speeds where it holds alone
  // (0.5 lambda_h) and where it is blended into (2.90) (1 and 1.5 lambda_h). Before the axial
  // model was scaled by the level-flight inflow it jumped there by 0.2 lambda_h at mu_x = lambda_h.
  const double lh = std::sqrt(kCt / 2.0);
  for (double edgewise : {0.5, 1.0, 1.5})
    EXPECT_LT(largest_step(edgewise * lh, edgewise * lh, -lh, lh), 0.01 * lh) << edgewise;
}

TEST(RotorInflow, LevelFlightInflowIsTheRootOfMomentumTheory) {
  // The closed form solves (2.90) at mu_z = 0 (to rounding), and is lambda_h in hover.
  const double lh = std::sqrt(kCt / 2.0);
  EXPECT_NEAR(level_flight_inflow(kCt, 0.0), lh, 1e-15);
  for (double mu_x : {0.01, 0.05, 0.3}) {
    const double l = level_flight_inflow(kCt, mu_x);
    EXPECT_NEAR(2.0 * l * std::sqrt(mu_x * mu_x + l * l), kCt, 1e-15) << mu_x;
    EXPECT_NEAR(l, forward_flight_inflow(kCt, mu_x, 0.0), 1e-12) << mu_x;
  }
}

TEST(RotorInflow, HighSpeedLimitIsGlauert) {
  // lambda_i -> C_T / (2 mu) for mu >> lambda (Glauert's high-speed approximation), to 1 %
  // at mu = 0.3 where (mu_z - lambda)^2 / mu^2 is about 1e-3.
  EXPECT_NEAR(uniform_inflow(kCt, 0.3, 0.0), kCt / 0.6, 0.01 * kCt / 0.6);
}

TEST(RotorInflow, NoNanInVerticalDescentAtAnyRate) {
  for (double mu_z = -0.2; mu_z <= 0.2; mu_z += 1e-4) {
    EXPECT_TRUE(std::isfinite(uniform_inflow(kCt, 0.0, mu_z))) << mu_z;
    EXPECT_GE(uniform_inflow(kCt, 0.0, mu_z), 0.0) << mu_z;
  }
}

TEST(RotorInflow, GlauertNonUniformInflow) {
  const double lh = std::sqrt(kCt / 2.0);
  const GlauertInflow hover = glauert_inflow(lh, 0.0, 0.0);
  EXPECT_EQ(hover.wake_skew_rad, 0.0);
  EXPECT_EQ(hover.lambda_1c, 0.0);
  // chi = pi/2 (flow through the disc vanishing): tan(pi/4) = cot(pi/4) = 1, lambda_1c = lambda_0.
  const GlauertInflow edge = glauert_inflow(0.01, 0.2, 0.01);
  EXPECT_NEAR(edge.wake_skew_rad, M_PI / 2.0, 1e-12);
  EXPECT_NEAR(edge.lambda_1c, 0.01, 1e-12);
  // (2.92) in forward flight: lambda_1c = lambda_0 tan(chi / 2) with chi = atan(mu / (lambda_0 - mu_z)).
  const GlauertInflow cruise = glauert_inflow(0.005, 0.25, -0.02);
  EXPECT_NEAR(cruise.lambda_1c, 0.005 * std::tan(std::atan(0.25 / 0.025) / 2.0), 1e-12);
  EXPECT_TRUE(std::isfinite(glauert_inflow(0.0, 0.0, 0.0).lambda_1c));
}

TEST(RotorInflow, TwoRotorsSolvedTogetherAreEachSolvedAlone) {
  // The main and tail rotors' solutions in one loop (RotorSystem) must give each rotor's own
  // solution to the bit: each lane takes the same Newton steps, stopping at its own test. Random
  // collectives, advance ratios (beyond the held mu = 1), climbs and descents (the regula falsi's
  // region, where the pair falls back to one by one), in and out of ground effect, and exact hover.
  BladeParameters main_blade, tail_blade;
  main_blade.solidity = 0.032, main_blade.twist_rad = -0.1, main_blade.lock_number = 6.0;
  tail_blade.solidity = 0.11, tail_blade.twist_rad = 0.0;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> theta(-0.1, 0.35), mu(0.0, 1.2), mu_z(-0.1, 0.1), rate(-0.02, 0.02);
  const auto draw = [&](int k) {
    BladeInputs in;
    in.theta_0_rad = theta(rng);
    in.mu = k % 7 == 0 ? 0.0 : mu(rng);
    in.mu_z = k % 5 == 0 ? 0.0 : mu_z(rng);
    in.p_bar = rate(rng);
    in.ground_effect = k % 3 == 0 ? 0.85 : 1.0;
    return in;
  };
  int both_by_newton = 0;
  for (int k = 0; k < 4000; ++k) {
    const BladeInputs a = draw(k), b = draw(k / 2);
    const auto [ta, tb] = solve_thrust_and_inflow(main_blade, a, tail_blade, b);
    const ThrustInflow alone_a = solve_thrust_and_inflow(main_blade, a), alone_b = solve_thrust_and_inflow(tail_blade, b);
    EXPECT_EQ(ta.thrust_coefficient, alone_a.thrust_coefficient) << k;
    EXPECT_EQ(ta.lambda_0, alone_a.lambda_0) << k;
    EXPECT_EQ(tb.thrust_coefficient, alone_b.thrust_coefficient) << k;
    EXPECT_EQ(tb.lambda_0, alone_b.lambda_0) << k;
    both_by_newton += a.mu_z <= 0.0 && b.mu_z <= 0.0 && alone_a.lambda_0 > 0.0 && alone_b.lambda_0 > 0.0;
  }
  EXPECT_GT(both_by_newton, 500);  // the lanes' loop itself was exercised, not only the fallback
}

}  // namespace
}  // namespace fdm::rotor
