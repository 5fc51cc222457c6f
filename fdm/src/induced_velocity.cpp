#include "fdm/induced_velocity.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fdm::rotor {
namespace {

// Momentum residual of (2.90) times its denominator, and its derivative in lambda.
struct Residual {
  double value, slope;
};
Residual momentum_residual(double lambda, double ct, double mu_x, double mu_z) {
  const double d = lambda - mu_z;
  const double root = std::sqrt(mu_x * mu_x + d * d);
  const double slope = 2.0 * root + (root > 0.0 ? 2.0 * lambda * d / root : 0.0);
  return {2.0 * lambda * root - ct, slope};
}

// The weight of the axial (vortex-ring) model in descent: 1 up to kAxialUntil lambda_h of edgewise
// speed, where (2.90) can have three roots (its largest root folds away at up to 0.64 lambda_h,
// found by sweeping mu_z from 0 to 10 lambda_h), then a smoothstep down to 0 at kAxialFrom.
constexpr double kAxialUntil = 0.75, kAxialFrom = 2.0;
// With its derivative in C_T for an iteration on the thrust: dt / dC_T = -(mu_x / lambda_h^2) /
// (kAxialFrom - kAxialUntil) / (4 lambda_h), since d lambda_h / dC_T = 1 / (4 lambda_h).
struct Sloped {
  double value, slope;
};
Sloped axial_weight_and_slope(double mu_x, double lambda_h) {
  if (!(lambda_h > 0.0)) return {0.0, 0.0};
  const double t = (mu_x / lambda_h - kAxialUntil) / (kAxialFrom - kAxialUntil);
  if (t <= 0.0) return {1.0, 0.0};
  if (t >= 1.0) return {0.0, 0.0};
  const double dt = -mu_x / ((kAxialFrom - kAxialUntil) * 4.0 * lambda_h * lambda_h * lambda_h);
  return {1.0 - t * t * (3.0 - 2.0 * t), -6.0 * t * (1.0 - t) * dt};
}
double axial_weight(double mu_x, double lambda_h) { return axial_weight_and_slope(mu_x, lambda_h).value; }

}  // namespace

double hover_inflow(double ct) { return std::copysign(std::sqrt(std::abs(ct) / 2.0), ct); }

namespace {

// The descent's axial regions, mu_z > 0, with `lh` as the inflow of level flight (lambda_h itself in
// axial flight), and their slopes in lh (infinite at the windmill brake state's corner).
Sloped axial_descent_regions(double lh, double mu_z) {
  if (mu_z <= 1.5 * lh) return {lh + mu_z, 1.0};             // (2.80): lh (1 + mu_D / lh)
  if (mu_z <= 2.0 * lh) return {7.0 * lh - 3.0 * mu_z, 7.0};  // (2.81): lh (7 - 3 mu_D / lh)
  const double half = mu_z / 2.0;                             // windmill brake (2.79)
  const double root = std::sqrt(std::max(half * half - lh * lh, 0.0));
  return {half - root, lh / root};
}
double axial_regions(double lh, double mu_z) {
  if (mu_z <= 0.0) {  // climb and hover (2.78), mu_C = -mu_z
    const double half = -mu_z / 2.0;
    return -half + std::sqrt(half * half + lh * lh);
  }
  return axial_descent_regions(lh, mu_z).value;
}

}  // namespace

double axial_inflow(double ct, double mu_z) { return axial_regions(std::sqrt(std::max(ct, 0.0) / 2.0), mu_z); }

double level_flight_inflow(double ct, double mu_x) {
  // (2.90) at mu_z = 0 is a quadratic in lambda^2: lambda^4 + mu_x^2 lambda^2 - lambda_h^4 = 0.
  const double lh2 = std::max(ct, 0.0) / 2.0, m2 = mu_x * mu_x;
  // The root written without the cancellation of sqrt(m2^2 + 4 lh2^2) - m2 at large mu_x.
  const double disc = std::sqrt(m2 * m2 + 4.0 * lh2 * lh2);
  return disc > 0.0 ? std::sqrt(2.0 * lh2 * lh2 / (disc + m2)) : 0.0;
}

namespace {

// Newton on (2.90) from `start` in the bracket [0, hi] of the largest root (below), safeguarded by
// bisection: at most 60 steps, never NaN.
double newton_in_bracket(double ct, double mu_x, double mu_z, double lh, double hi, double start) {
  double lo = 0.0, lambda = start;
  constexpr int kMaxSteps = 60;
  constexpr double kTolerance = 1e-13;
  for (int k = 0; k < kMaxSteps; ++k) {
    const Residual r = momentum_residual(lambda, ct, mu_x, mu_z);
    if (std::abs(r.value) <= kTolerance * ct) break;
    if (r.value > 0.0) hi = lambda; else lo = lambda;
    double next = r.slope > 0.0 ? lambda - r.value / r.slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket: bisect
    if (hi - lo <= kTolerance * lh) break;
    lambda = next;
  }
  return lambda;
}

// Every root lies below both max(mu_z, 0) + lambda_h (there |lambda - mu_z| >= lambda_h and
// lambda >= lambda_h) and C_T / (2 mu_x) (the root is at least mu_x): the residual is negative at 0
// and non-negative at this bound, a bracket of the largest root.
double root_bound(double ct, double mu_x, double mu_z, double lh) {
  const double hi = std::max(mu_z, 0.0) + lh;
  return mu_x > 0.0 ? std::min(hi, ct / (2.0 * mu_x)) : hi;
}

}  // namespace

double forward_flight_inflow(double ct, double mu_x, double mu_z) {
  if (!(ct > 0.0)) return 0.0;
  const double lh = std::sqrt(ct / 2.0), hi = root_bound(ct, mu_x, mu_z, lh);
  return newton_in_bracket(ct, mu_x, mu_z, lh, hi, hi);  // from the right: Newton descends monotonically on the convex branch
}

double forward_flight_inflow(double ct, double mu_x, double mu_z, double guess) {
  if (!(ct > 0.0)) return 0.0;
  const double lh = std::sqrt(ct / 2.0), hi = root_bound(ct, mu_x, mu_z, lh);
  // One root: in climb the residual increases for lambda >= 0; in descent with 4 mu_x^2 > C_T every
  // root is below C_T / (2 mu_x) < 2 mu_x, where the residual's slope 2 (mu_x^2 + d^2 + lambda d) /
  // sqrt(mu_x^2 + d^2) >= 2 (mu_x^2 - lambda^2 / 4) / sqrt(...) is positive (d = lambda - mu_z). Then
  // the safeguarded Newton finds it from any start in the bracket.
  const bool one_root = mu_z <= 0.0 || 4.0 * mu_x * mu_x > ct;
  const bool inside = guess > 0.0 && guess < hi;
  return newton_in_bracket(ct, mu_x, mu_z, lh, hi, one_root && inside ? guess : hi);
}

double uniform_inflow(double ct, double mu_x, double mu_z) {
  if (ct < 0.0) return -uniform_inflow(-ct, mu_x, -mu_z);
  if (!(ct > 0.0)) return 0.0;
  // No vortex ring in climb: (2.90) holds, and is (2.78) at mu_x = 0.
  if (mu_z <= 0.0) return forward_flight_inflow(ct, mu_x, mu_z);
  // In descent the vortex ring's blend, written once (descent_inflow); with no root to start from,
  // (2.90)'s is found from its upper bound.
  double from_bound = 0.0;
  return descent_inflow(ct, mu_x, mu_z, from_bound).inflow;
}

InflowSlope descent_inflow(double ct, double mu_x, double mu_z, double& forward_root) {
  if (!(ct > 0.0) || mu_z <= 0.0) return {uniform_inflow(ct, mu_x, mu_z), std::nan("")};  // no slope here
  // The value: the blend of the axial regions and (2.90), U = w A + (1 - w) F; the slope by the chain rule:
  // U = w A + (1 - w) F, dU/dC_T = w' (A - F) + w A' + (1 - w) F', with A' = dA/dl_f dl_f/dC_T (l_f^4 +
  // mu_x^2 l_f^2 = C_T^2 / 4 differentiated) and F' = 1 / (d residual / d lambda) at (2.90)'s root.
  const Sloped w = axial_weight_and_slope(mu_x, hover_inflow(ct));
  double axial = 0.0, axial_slope = 0.0;
  if (w.value > 0.0) {
    const double lf = level_flight_inflow(ct, mu_x);
    const Sloped a = axial_descent_regions(lf, mu_z);
    axial = a.value, axial_slope = a.slope * ct / (4.0 * lf * (2.0 * lf * lf + mu_x * mu_x));
  }
  if (w.value >= 1.0) return {axial, axial_slope};
  forward_root = forward_flight_inflow(ct, mu_x, mu_z, forward_root);
  const double forward_slope = 1.0 / momentum_residual(forward_root, ct, mu_x, mu_z).slope;
  return {w.value * axial + (1.0 - w.value) * forward_root,
          w.slope * (axial - forward_root) + w.value * axial_slope + (1.0 - w.value) * forward_slope};
}

double vortex_ring_weight(double ct, double mu_x) { return axial_weight(mu_x, hover_inflow(ct)); }

double glauert_lambda_1c(double lambda_0, double mu_x, double mu_z) {
  // (2.92) below chi = pi/2, (2.93) above, by the half-angle identities tan(chi/2) = sin chi / (1 + cos chi)
  // and cot(chi/2) = (1 + cos chi) / sin chi (no trigonometric calls; they meet at 1 at chi = pi/2).
  const double through = lambda_0 - mu_z;
  const double r = std::sqrt(mu_x * mu_x + through * through);
  if (!(r > 0.0 && mu_x > 0.0)) return 0.0;
  return lambda_0 * (through >= 0.0 ? mu_x / (r + through) : (r + through) / mu_x);
}

GlauertInflow glauert_inflow(double lambda_0, double mu_x, double mu_z) {
  GlauertInflow g;
  g.lambda_0 = lambda_0;
  // (2.94) written with atan2: chi in [0, pi], pi/2 where the flow through the disc vanishes.
  g.wake_skew_rad = std::atan2(mu_x, lambda_0 - mu_z);
  if (g.wake_skew_rad < 0.0) g.wake_skew_rad += std::numbers::pi;
  g.lambda_1c = glauert_lambda_1c(lambda_0, mu_x, mu_z);
  return g;
}

}  // namespace fdm::rotor
