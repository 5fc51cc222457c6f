// The thrust and inflow in descent (issue 5): where the vortex ring model has no weight, the nested
// problem lambda_0 = ge uniform_inflow(C_T(lambda_0)) is solved as one equation by Newton (and a
// negative thrust as its mirror image) instead of a regula falsi around (2.90)'s own iteration, and
// in the vortex ring and its blend by Newton's steps on the nested residual where they are safe.
// Against references written here by plain bisection, over the R44's main and tail rotors in
// descent: the residual of the coupled equation, the agreement with the nested solution, the
// continuity where the solver changes its path, and determinism.
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "fdm/blade_element.h"
#include "fdm/induced_velocity.h"
#include "r44_main_rotor.h"

namespace fdm::rotor {
namespace {

// Bisection of an increasing f on [lo, hi] with f(lo) <= 0 <= f(hi), to an interval of 1e-16
// (below the solvers' tolerances; 200 halvings from any bracket of order 1 are more than enough).
template <class F>
double bisect(F f, double lo, double hi) {
  for (int k = 0; k < 200 && hi - lo > 1e-16; ++k) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

// The coupled solution lambda_0 = ge inflow(c0 + c1 lambda_0) by bisection. Its residual increases
// strictly (blade_element.h); the root lies between 0 and ge inflow(c0), of either sign.
template <class Inflow>
double coupled_reference(const BladeParameters& b, BladeInputs in, Inflow inflow) {
  in.lambda_0 = 0.0;
  const double c0 = thrust_coefficient(b, in), c1 = thrust_coefficient_slope(b), mu = std::min(in.mu, 1.0);
  const auto residual = [&](double l) { return l - in.ground_effect * inflow(c0 + c1 * l, mu, in.mu_z); };
  const double end = -residual(0.0);
  return bisect(residual, std::min(0.0, end), std::max(0.0, end));
}

// The nested solution as the model defines it: the outer iteration by bisection on uniform_inflow.
double nested_reference(const BladeParameters& b, const BladeInputs& in) {
  return coupled_reference(b, in, [](double ct, double mu, double mu_z) { return uniform_inflow(ct, mu, mu_z); });
}

// Where (2.90) holds alone: its root by bisection (unique in climb and for mu > lambda_h / sqrt(2),
// blade_element.cpp), then the outer bisection on it. Independent of uniform_inflow's iteration.
double momentum_root(double ct, double mu, double mu_z) {
  if (ct < 0.0) return -momentum_root(-ct, mu, -mu_z);
  const auto g = [&](double m) { return 2.0 * m * std::sqrt(mu * mu + (m - mu_z) * (m - mu_z)) - ct; };
  // Every root is below C_T / (2 mu) (the root is at least mu) and below max(mu_z, 0) + lambda_h.
  const double hi = std::max(mu_z, 0.0) + std::sqrt(ct / 2.0);
  return bisect(g, 0.0, mu > 0.0 ? std::min(hi, ct / (2.0 * mu)) : hi);
}
double forward_flight_reference(const BladeParameters& b, const BladeInputs& in) {
  return coupled_reference(b, in, momentum_root);
}

// The thrust at zero inflow, and whether the solver takes one of its Newton paths there: climb or
// level flight, or descent beyond the vortex ring's reach at that thrust (blade_element.cpp).
double thrust_at_zero_inflow(const BladeParameters& b, BladeInputs in) {
  in.lambda_0 = 0.0;
  return thrust_coefficient(b, in);
}
bool by_newton(const BladeParameters& b, const BladeInputs& in) {
  const double c0 = thrust_at_zero_inflow(b, in), sign = c0 < 0.0 ? -1.0 : 1.0;
  return c0 != 0.0 && (sign * in.mu_z <= 0.0 || vortex_ring_weight(sign * c0, std::min(in.mu, 1.0)) == 0.0);
}

struct Rotor {
  const char* name;
  BladeParameters blade;
  double pitch_min_rad, pitch_max_rad;
};
std::vector<Rotor> r44_rotors() {
  const MainRotorParameters m = test_vehicles::r44_main_rotor();
  const TailRotorParameters t = test_vehicles::r44_tail_rotor();
  return {{"main", blade_parameters(m.blades, m.rotation), m.collective_min_rad, m.collective_max_rad},
          {"tail", blade_parameters(t.blades, Rotation::CounterClockwise), t.pitch_right_rad, t.pitch_left_rad}};
}

// The sweep: each rotor's pitch over its travel, edgewise speed 0..0.35, descent 0..3 lambda_h (of
// the thrust at zero inflow), ground effect from its strongest (0.75 at z = R / 2) to none.
template <class Check>
void sweep(Check check) {
  for (const Rotor& r : r44_rotors())
    for (int i = 0; i <= 8; ++i)
      for (int j = 0; j <= 35; ++j)
        for (int k = 0; k <= 12; ++k)
          for (double ge : {0.75, 0.9, 1.0}) {
            BladeInputs in;
            in.theta_0_rad = r.pitch_min_rad + i / 8.0 * (r.pitch_max_rad - r.pitch_min_rad);
            in.mu = 0.01 * j;
            in.ground_effect = ge;
            const double lh = std::sqrt(std::abs(thrust_coefficient(r.blade, in)) / 2.0);
            in.mu_z = k / 4.0 * lh;
            check(r, in, lh);
          }
}

TEST(InflowDescent, SolvesTheCoupledEquationAndAgreesWithTheNestedSolution) {
  // The solution is lambda_0 = ge uniform_inflow(C_T) with C_T the blade element thrust at it.
  // The thrust is the linear form at the solution's inflow (rounding: 1e-16 on C_T up to 0.1).
  // The inflow, on the Newton paths: Newton stops at |h| <= 1e-15 (C_T units) or a bracket of
  // 1e-14, and h's slope is at least 2 mu - c1 > 0.07 there, so lambda_0 is within about 2e-14 of
  // the root; the reference's inner (2.90) iteration stops at 1e-13 C_T of its residual (slope 0.05
  // or more: 2e-13 of lambda at C_T = 0.1), its bisection at 1e-16: 3e-13 in all. In the vortex
  // ring and the blend (Newton's and regula falsi's steps on the nested residual): the iteration
  // stops at a bracket of 1e-12, a residual of 1e-15 or a Newton step of 1e-15, its inner (2.90) at
  // the same 1e-13 C_T: 1.5e-12. A wrong root or region would be off by 1e-4 or more.
  double worst_newton = 0.0, worst_nested = 0.0, worst_residual = 0.0;
  int newton = 0, points = 0;
  sweep([&](const Rotor& r, BladeInputs in, double) {
    const ThrustInflow s = solve_thrust_and_inflow(r.blade, in);
    const bool fast = by_newton(r.blade, in);
    const double error = std::abs(s.lambda_0 - nested_reference(r.blade, in));
    const double residual = std::abs(s.lambda_0 - in.ground_effect * uniform_inflow(s.thrust_coefficient, in.mu, in.mu_z));
    EXPECT_LT(error, fast ? 3e-13 : 1.5e-12) << r.name << " theta " << in.theta_0_rad << " mu " << in.mu << " mu_z "
                                             << in.mu_z << " ge " << in.ground_effect;
    // The nested iteration's own residual is its error times the residual's slope, up to 20 in the
    // vortex ring (the axial pieces' slope 7 in lambda_h, d lambda_h / d C_T = 1 / (4 lambda_h)):
    // the Newton paths' only.
    if (fast) {
      EXPECT_LT(residual, 3e-13) << r.name << " mu " << in.mu << " mu_z " << in.mu_z;
    }
    (fast ? worst_newton : worst_nested) = std::max(fast ? worst_newton : worst_nested, error);
    if (fast) worst_residual = std::max(worst_residual, residual);
    in.lambda_0 = s.lambda_0;
    EXPECT_NEAR(s.thrust_coefficient, thrust_coefficient(r.blade, in), 1e-16);
    ++points;
    newton += fast;
  });
  std::printf("against the nested reference: Newton paths %.2g, vortex ring and blend %.2g; residual (Newton paths) %.2g; %d of %d by Newton\n",
              worst_newton, worst_nested, worst_residual, newton, points);
  EXPECT_GT(newton, points / 3);  // the Newton paths were exercised, not only the nested one
}

TEST(InflowDescent, BeyondTheVortexRingItIsTheRootOfMomentumTheory) {
  // Where the axial weight is 0 the solution is (2.90)'s unique root at the coupled thrust, found
  // here by bisection alone (no uniform_inflow): to 3e-14 (the Newton's 2e-14, above, and the
  // references' 1e-16 bisections). In ge-scaled form the residual h(m) = 2 m sqrt(mu^2 + (m -
  // mu_z)^2) - C_T of m = lambda_0 / ge is at most the Newton's stop, 1e-15, plus h's slope (below
  // 2 - c1 < 2.2) times the last bracket, 1e-14, and rounding.
  double worst = 0.0, worst_h = 0.0;
  int checked = 0;
  sweep([&](const Rotor& r, const BladeInputs& in, double) {
    if (!(in.mu_z > 0.0 && by_newton(r.blade, in))) return;
    const ThrustInflow s = solve_thrust_and_inflow(r.blade, in);
    const double error = std::abs(s.lambda_0 - forward_flight_reference(r.blade, in));
    EXPECT_LT(error, 3e-14) << r.name << " theta " << in.theta_0_rad << " mu " << in.mu << " mu_z " << in.mu_z;
    const double m = s.lambda_0 / in.ground_effect, d = m - in.mu_z;
    const double h = 2.0 * m * std::sqrt(in.mu * in.mu + d * d) - s.thrust_coefficient;
    EXPECT_LT(std::abs(h), 2.3e-14) << r.name << " mu " << in.mu << " mu_z " << in.mu_z;
    worst = std::max(worst, error), worst_h = std::max(worst_h, std::abs(h));
    ++checked;
  });
  std::printf("descent beyond the vortex ring: %d points, against bisection %.2g, |h| %.2g\n", checked, worst, worst_h);
  EXPECT_GT(checked, 1000);
}

// Neighbours across a boundary, e (relative) apart: the solution's change is its slope times the step
// (below 1e-12 here) plus both sides' tolerances (2e-13 each, above).
double jump_across(const BladeParameters& b, BladeInputs in, double BladeInputs::*x, double at, double e) {
  in.*x = at * (1.0 - e);
  const double below = solve_thrust_and_inflow(b, in).lambda_0;
  in.*x = at * (1.0 + e);
  return std::abs(solve_thrust_and_inflow(b, in).lambda_0 - below);
}

TEST(InflowDescent, ContinuousWhereThePathChanges) {
  for (const Rotor& r : r44_rotors())
    for (int i = 0; i <= 8; ++i)
      for (double ge : {0.75, 1.0}) {
        BladeInputs in;
        in.theta_0_rad = r.pitch_min_rad + i / 8.0 * (r.pitch_max_rad - r.pitch_min_rad);
        in.ground_effect = ge;
        const double lh = std::sqrt(std::abs(thrust_coefficient(r.blade, in)) / 2.0);
        if (!(lh > 0.0)) continue;
        // w = 0 at the thrust at zero inflow: Newton on one side, the nested iteration on the other.
        for (double descent : {0.5, 1.5, 3.0}) {
          in.mu_z = descent * lh;
          EXPECT_LT(jump_across(r.blade, in, &BladeInputs::mu, 2.0 * lh, 1e-13), 1e-12) << r.name << " w = 0";
          // Through the model's own w = 1 and w = 0 (0.75 and 2 lambda_h of the solution's thrust,
          // below c0's) and on: edgewise speed 0..3 lambda_h in steps of 1.5e-4 lambda_h. The
          // solution's slope in mu is below 3 (the blend's, (A - F) 1.5 / (1.25 lambda_h) with A - F
          // under 2.5 lambda_h), so 5e-4 lambda_h per step; a switch between roots would be of
          // order lambda_h.
          double prev = solve_thrust_and_inflow(r.blade, in).lambda_0, worst = 0.0;
          for (int n = 1; n <= 20000; ++n) {
            in.mu = n * 1.5e-4 * lh;
            const double now = solve_thrust_and_inflow(r.blade, in).lambda_0;
            worst = std::max(worst, std::abs(now - prev));
            prev = now;
          }
          EXPECT_LT(worst, 5e-4 * lh) << r.name << " descent " << descent;
          in.mu = 0.0;
        }
        // mu_z = 0: climb and descent, on either of their paths.
        for (double edgewise : {0.5, 1.0, 3.0, 6.0}) {
          in.mu = edgewise * lh;
          in.mu_z = -1e-13;
          const double climb = solve_thrust_and_inflow(r.blade, in).lambda_0;
          in.mu_z = 1e-13;
          EXPECT_LT(std::abs(solve_thrust_and_inflow(r.blade, in).lambda_0 - climb), 1e-12) << r.name << " mu_z = 0";
        }
      }
}

TEST(InflowDescent, NegativeThrustIsTheMirrorImage) {
  // A tail rotor's pitch below its zero-thrust pitch: the solution is the mirror of the reversed
  // problem's (induced_velocity.h), at the same tolerance as the nested reference.
  const Rotor tail = r44_rotors()[1];
  for (double mu : {0.0, 0.05, 0.2})
    for (double mu_z : {-0.01, -1e-6, 0.0, 1e-6, 0.01}) {
      BladeInputs in;
      in.theta_0_rad = tail.pitch_min_rad;
      in.mu = mu, in.mu_z = mu_z;
      const ThrustInflow s = solve_thrust_and_inflow(tail.blade, in);
      ASSERT_LT(s.thrust_coefficient, 0.0);
      EXPECT_NEAR(s.lambda_0, nested_reference(tail.blade, in), 2e-13) << mu << " " << mu_z;
    }
}

TEST(InflowDescent, TheDescentInflowIsUniformInflowWithItsSlope) {
  // Without a start for (2.90) (0: none) descent_inflow's value is uniform_inflow's to the bit; its
  // slope is the central difference's (step 1e-7 C_T: truncation (1e-7)^2 times the curvature, and
  // rounding 1e-16 / 1e-7 relative) to 1e-6 relative, away from the axial pieces' kinks (1.5 and 2
  // l_f, where the difference straddles them: skipped within 1e-4 of them).
  const double ct = 0.0025, lh = std::sqrt(ct / 2.0);
  int checked = 0;
  for (double edgewise : {0.0, 0.5, 0.8, 1.0, 1.4, 1.9})
    for (double descent : {0.1, 0.5, 1.2, 1.7, 2.5, 4.0}) {
      const double mu = edgewise * lh, mu_z = descent * lh;
      double none = 0.0;
      const InflowSlope u = descent_inflow(ct, mu, mu_z, none);
      EXPECT_EQ(u.inflow, uniform_inflow(ct, mu, mu_z)) << edgewise << " " << descent;
      const double lf = level_flight_inflow(ct, mu), h = 1e-7 * ct;
      if (std::abs(mu_z - 1.5 * lf) < 1e-4 || std::abs(mu_z - 2.0 * lf) < 1e-4) continue;
      const double difference = (uniform_inflow(ct + h, mu, mu_z) - uniform_inflow(ct - h, mu, mu_z)) / (2.0 * h);
      EXPECT_NEAR(u.slope_per_ct, difference, 1e-6 * std::abs(difference)) << edgewise << " " << descent;
      ++checked;
    }
  EXPECT_GT(checked, 30);
}

TEST(InflowDescent, SameInputsSameBits) {
  // Determinism: no state is kept between calls, so repeated and interleaved calls give the same bits.
  std::vector<ThrustInflow> first;
  sweep([&](const Rotor& r, const BladeInputs& in, double) { first.push_back(solve_thrust_and_inflow(r.blade, in)); });
  std::size_t i = 0;
  sweep([&](const Rotor& r, const BladeInputs& in, double) {
    const ThrustInflow again = solve_thrust_and_inflow(r.blade, in);
    EXPECT_EQ(again.lambda_0, first[i].lambda_0);
    EXPECT_EQ(again.thrust_coefficient, first[i].thrust_coefficient);
    ++i;
  });
}

}  // namespace
}  // namespace fdm::rotor
