#include "fdm/blade_element.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "fdm/induced_velocity.h"

namespace fdm::rotor {
namespace {

// The closed forms assume attached flow on the advancing and retreating sides; beyond mu = 1 the
// reversed-flow region (ignored, spec 2.5.4 assumptions) dominates and (2.201) would divide by
// zero at mu = sqrt(2) B. The advance ratio is held at 1 there.
constexpr double kMaxMu = 1.0;

double sense(Rotation r) { return r == Rotation::CounterClockwise ? 1.0 : -1.0; }

}  // namespace

void check(const RotorBlades& r, const char* what) {
  const auto fail = [&](const char* why) { throw std::invalid_argument(std::string(what) + ": " + why); };
  if (!(r.radius_m > 0.0)) fail("the radius must be positive");
  if (r.count < 1) fail("at least one blade");
  if (!(r.chord_m > 0.0)) fail("the chord must be positive");
  if (!(r.lift_slope_per_rad > 0.0)) fail("the lift slope must be positive");
  if (!(r.tip_loss > 0.0 && r.tip_loss <= 1.0)) fail("the tip loss factor must be in (0, 1]");
  if (!(r.induced_power_factor >= 1.0)) fail("the induced power factor must be at least 1");
}

double disc_area_m2(const RotorBlades& r) { return std::numbers::pi * r.radius_m * r.radius_m; }

BladeParameters blade_parameters(const RotorBlades& r, Rotation rotation, double lock_number) {
  BladeParameters b;
  b.rotation = rotation;
  b.lift_slope_per_rad = r.lift_slope_per_rad;
  b.solidity = r.count * r.chord_m / (std::numbers::pi * r.radius_m);
  b.tip_loss = r.tip_loss;
  b.twist_rad = r.twist_rad;
  b.lock_number = lock_number;
  b.drag_0 = r.drag_0, b.drag_1 = r.drag_1, b.drag_2 = r.drag_2;
  b.induced_power_factor = r.induced_power_factor;
  return b;
}

double thrust_coefficient(const BladeParameters& b, const BladeInputs& in) {
  const double B = b.tip_loss, mu = std::min(in.mu, kMaxMu), mu2 = mu * mu;
  const double lambda = in.mu_z - in.lambda_0;
  const double B2 = B * B, B3 = B2 * B, B4 = B3 * B;
  return 0.5 * b.lift_slope_per_rad * b.solidity *
         (in.theta_0_rad * (B3 / 3.0 + mu2 * B / 2.0) + b.twist_rad * (B4 / 4.0 + mu2 * B2 / 4.0) +
          lambda * B2 / 2.0 + sense(b.rotation) * in.p_bar * mu * B2 / 4.0);
}

double thrust_coefficient_slope(const BladeParameters& b) {
  return -0.25 * b.lift_slope_per_rad * b.solidity * b.tip_loss * b.tip_loss;
}

Flapping flapping(const BladeParameters& b, const BladeInputs& in) {
  const double d = sense(b.rotation);
  const double B = b.tip_loss, B2 = B * B, B3 = B2 * B;
  const double mu = std::min(in.mu, kMaxMu), mu2 = mu * mu;
  const double lambda = in.mu_z - in.lambda_0;
  const double g = b.lock_number;
  const double p = d * in.p_bar, q = in.q_bar;
  Flapping f;
  // Mean of the moment balance (2.200)/(2.203), with the twist.
  f.beta_0 = 0.5 * g *
                 (in.theta_0_rad * B2 * (B2 + mu2) / 4.0 + b.twist_rad * B3 * (B2 / 5.0 + mu2 / 6.0) +
                  lambda * B3 / 3.0 + mu * B3 * p / 6.0) -
             in.weight_term;
  // sin psi harmonic (2.201)/(2.204); the rate terms need a Lock number (0: a blade without
  // aerodynamic damping would not follow the shaft; held at the shaft then).
  const double rate_q = g > 0.0 ? 16.0 * q / (g * B2) : 0.0;
  const double rate_p = g > 0.0 ? 16.0 * p / (g * B2) : 0.0;
  f.beta_1c = (-2.0 * mu * (4.0 / 3.0 * B * in.theta_0_rad + B2 * b.twist_rad + lambda) - p * B2 + rate_q) /
              (B2 - mu2 / 2.0);
  // cos psi harmonic (2.202)/(2.205), with Glauert's lambda_1c.
  f.beta_1s = (-4.0 / 3.0 * mu * B * f.beta_0 + q * B2 - in.lambda_1c * B2 + rate_p) / (B2 + mu2 / 2.0);
  return f;
}

namespace {

// Climb, hover and forward flight without descent, positive thrust: (2.90) holds alone, so the
// thrust and the inflow solve together as one equation, h(l) = 2 l sqrt(mu^2 + (l - mu_z)^2) -
// (c0 + c1 l) = 0, increasing and convex for l >= 0 >= mu_z. Newton from an upper bound of the root
// descends monotonically onto it; a bisection guard keeps it in [0, upper].
// The upper bound: for a unit (a, b) >= 0, sqrt(mu^2 + d^2) >= a mu + b d (Cauchy-Schwarz; d =
// l - mu_z >= 0), so h(l) >= q(l) = 2 b l^2 + (2 (a mu - b mu_z) - c1) l - c0, increasing for l >= 0,
// and the root of q is at or above that of h, for any such (a, b). The nearer (a, b) is to the
// direction of (mu, l - mu_z) at the root, the nearer the bound: along (mu, -mu_z) q is h itself in
// hover and axial climb; then along (mu, l_1 - mu_z) with that first bound l_1 it is within 1e-4 or
// so of the root in forward flight too. From there one or two Newton steps reach the root (three
// to five from the cruder sqrt(c0 / 2), c0 / (2 mu); the bench's hover and cruise steps).
// q's smallest positive root, without cancellation: in climb (q2 >= 0) its only one; in descent
// (`Descent`: q2 may be negative) the nearer of two, and no bound (infinity) where q has none.
template <bool Descent>
double quadratic_bound(double c0, double c1, double mu, double mu_z, double a, double b) {
  const double q1 = 2.0 * (a * mu - b * mu_z) - c1, q2 = 2.0 * b;
  const double disc = q1 * q1 + 4.0 * q2 * c0;
  if constexpr (!Descent) return 2.0 * c0 / (q1 + std::sqrt(disc));
  const double den = disc >= 0.0 ? q1 + std::sqrt(disc) : 0.0;
  return den > 0.0 ? 2.0 * c0 / den : std::numeric_limits<double>::infinity();
}

// Descent in forward flight where the axial model has no weight (vortex_ring_weight(c0, mu) = 0,
// so mu >= 2 lambda_h(c0) = sqrt(2 c0)): uniform_inflow is (2.90) alone at every thrust the
// solution can have (C_T = c0 + c1 l <= c0 for l >= 0, and the weight does not rise as the thrust
// falls), and the nested problem l = ge uniform_inflow(c0 + c1 l) is h(l) = 0 as in climb, now with
// mu_z > 0 (in ge-scaled form, c1 standing for ge c1).
// A bracket and uniqueness (c1 <= 0, thrust_coefficient_slope): h(0) = -c0 < 0; at L = c0 / (2 mu),
// h(L) >= 2 L mu - c0 - c1 L = -c1 L >= 0.
// h'(l) = 2 (mu^2 + d^2 + l d) / sqrt(mu^2 + d^2) - c1 with d = l - mu_z, and mu^2 + d^2 + l d >=
// mu^2 - l^2 / 4 (its least value over d), positive for l < 2 mu. L < 2 mu because c0 < 4 mu^2
// (mu^2 >= 2 c0). So h increases strictly on [0, L]: one root there, and none beyond, since any root
// has 2 l mu <= 2 l sqrt(mu^2 + d^2) = C_T <= c0, l <= L. h need not be convex (d < 0 in descent):
// Newton's step is guarded by bisection on the bracket, which the lane keeps. The quadratic bounds
// hold here too (Cauchy-Schwarz needs no sign of d; where q2 < 0, h >= q = 0 at q's first root, so
// the root lies at or below it), and min(L, ...) keeps the upper end within [0, L].
// The upper bound of the root: q's along (mu, -mu_z), then along (mu, l_1 - mu_z); in descent
// within L = c0 / (2 mu) as well.
template <bool Descent>
[[gnu::always_inline]] inline double upper_bound(double c0, double c1, double mu, double mu_z) {
  const double n = std::sqrt(mu * mu + mu_z * mu_z);
  double first = n > 0.0 ? quadratic_bound<Descent>(c0, c1, mu, mu_z, mu / n, -mu_z / n)
                         : quadratic_bound<Descent>(c0, c1, mu, mu_z, 0.0, 1.0);
  if constexpr (Descent) first = std::min(c0 / (2.0 * mu), first);
  const double d1 = first - mu_z, n1 = std::sqrt(mu * mu + d1 * d1);  // climb: d1 > 0; descent: n1 >= mu > 0
  return std::min(first, quadratic_bound<Descent>(c0, c1, mu, mu_z, mu / n1, d1 / n1));
}

// One solution of h(l) = 0 by Newton from an upper bound of the root, as a lane that advances a
// step at a time: one rotor's solution runs one lane, the two rotors' solution two in one loop.
struct NewtonLane {
  double c0, c1, mu, mu_z;
  double lo, hi, l;
  bool done = false;

  NewtonLane(double c0_, double c1_, double mu_, double mu_z_, double upper)
      : c0(c0_), c1(c1_), mu(mu_), mu_z(mu_z_), lo(0.0), hi(upper), l(upper) {}
  void step() {
    const double d = l - mu_z, root = std::sqrt(mu * mu + d * d);
    const double h = 2.0 * l * root - (c0 + c1 * l);
    if (std::abs(h) <= 1e-15) {
      done = true;
      return;
    }
    if (h > 0.0) hi = l; else lo = l;
    const double slope = 2.0 * root + (root > 0.0 ? 2.0 * l * d / root : 0.0) - c1;
    double next = l - h / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (hi - lo <= 1e-14) {
      done = true;
      return;
    }
    l = next;
  }
  ThrustInflow result() const { return {c0 + c1 * l, l}; }
};
constexpr int kMaxNewtonSteps = 60;

NewtonLane solved(NewtonLane lane) {
  for (int k = 0; k < kMaxNewtonSteps && !lane.done; ++k) lane.step();
  return lane;
}

// In ground effect the inflow is ge times the free-air inflow m of the same thrust: solved in m,
// the thrust's slope in m is ge c1 (the same convex problem).
ThrustInflow from_ground_effect(ThrustInflow t, double ge) {
  t.lambda_0 *= ge;
  return t;
}

// The vortex ring and its blend (descent, c0 > 0 after the mirror, below): R(l) = l - ge
// uniform_inflow(c0 + c1 l) = 0, bracketed by 0 and the inflow at lambda_0 = 0 (R increases, see
// blade_element.h). Each step is Newton's from the last point, R' = 1 - ge c1 dU/dC_T
// (descent_inflow), where it lands inside the bracket and at least halves the step before it (so
// that the bracket shrinks; a kink of the axial pieces or the windmill brake state's corner, where
// the slope is infinite, would otherwise stall it); else the Illinois variant of regula falsi's. Both
// keep the bracket, so the iteration converges either way. Newton starts from 0 (its first step
// inside the bracket is taken as it is), and the far end's residual, of the other sign, is worked
// out only for a regula falsi step: most solutions never need it. Where the blend needs (2.90)'s
// root it starts from the last residual's (the thrusts converge with the iteration).
ThrustInflow solve_in_descent(double c0, double c1, double mu, double mu_z, double ge) {
  double forward_root = 0.0;  // none yet
  struct Point {
    double at, value, slope;
  };
  auto residual = [&](double l) {
    const InflowSlope u = descent_inflow(c0 + c1 * l, mu, mu_z, forward_root);
    return Point{l, l - ge * u.inflow, 1.0 - ge * c1 * u.slope_per_ct};
  };
  Point last = residual(0.0);
  double a = 0.0, fa = last.value;
  if (fa == 0.0) return {c0, 0.0};
  double z = -fa, fz = std::numeric_limits<double>::quiet_NaN();  // the inflow at lambda_0 = 0: the other end
  bool z_known = false;
  int side = 0;
  constexpr int kMaxSteps = 60;
  constexpr double kTolerance = 1e-12;
  double step_before = std::numeric_limits<double>::infinity();
  for (int k = 0; k < kMaxSteps && std::abs(z - a) > kTolerance && fz != 0.0; ++k) {
    const double newton = last.at - last.value / last.slope;
    const bool by_newton = std::isfinite(newton) && (newton - a) * (newton - z) < 0.0 &&
                           2.0 * std::abs(newton - last.at) <= step_before;
    if (!by_newton && !z_known) fz = residual(z).value, z_known = true;
    const double l = by_newton ? newton : (a * fz - z * fa) / (fz - fa);
    step_before = std::abs(l - last.at);
    last = residual(l);
    const double fl = last.value;
    if ((fl > 0.0) != (fa > 0.0)) {  // the far end's side (R(a) and R(z) have opposite signs)
      z_known = true;
      z = l, fz = fl;
      if (side == -1 && !by_newton) fa /= 2.0;  // Illinois: halve the stale end's value
      side = by_newton ? 0 : -1;
    } else {
      a = l, fa = fl;
      if (side == 1 && !by_newton) fz /= 2.0;
      side = by_newton ? 0 : 1;
    }
    if (std::abs(fl) < 1e-15 || (by_newton && step_before <= 1e-15)) break;
  }
  const double l = std::abs(fz) < std::abs(fa) ? z : a;
  return {c0 + c1 * l, l};
}

// The solver's form of one rotor's problem: C_T = c0 + c1 lambda_0 at the held advance ratio, and
// the path it takes: Newton on h (climb and level flight, or descent beyond the vortex ring's
// reach) or the safeguarded iteration on the nested inflow. Negative thrust at zero inflow (c0 < 0,
// a tail rotor near zero pitch) is solved as its mirror image on every path: uniform_inflow(C_T,
// mu, mu_z) = -uniform_inflow(-C_T, mu, -mu_z) exactly for C_T != 0 (induced_velocity.h), so with
// l = -l' the equation l = ge uniform_inflow(c0 + c1 l, mu, mu_z) is l' = ge uniform_inflow(-c0 +
// c1 l', mu, -mu_z), the same problem with c0' = -c0 > 0 and mu_z' = -mu_z; `sign` turns it back.
enum class Path { NewtonClimb, NewtonDescent, Nested };
struct ThrustProblem {
  double c0, c1, mu, mu_z, sign;
  Path path;
  bool by_newton() const { return path != Path::Nested; }
};
[[gnu::always_inline]] inline ThrustProblem thrust_problem(const BladeParameters& b, BladeInputs in) {
  in.lambda_0 = 0.0;
  const double c0 = thrust_coefficient(b, in), mu = std::min(in.mu, kMaxMu), c1 = thrust_coefficient_slope(b);
  const double sign = c0 < 0.0 ? -1.0 : 1.0, c0_m = sign * c0, mu_z_m = sign * in.mu_z;
  const Path path = !(c0_m > 0.0)                         ? Path::Nested  // c0 = 0 (l = 0) or not a number
                    : mu_z_m <= 0.0                       ? Path::NewtonClimb
                    : vortex_ring_weight(c0_m, mu) == 0.0 ? Path::NewtonDescent
                                                          : Path::Nested;
  return {c0_m, c1, mu, mu_z_m, sign, path};
}

[[gnu::always_inline]] inline NewtonLane lane(const ThrustProblem& p, const BladeInputs& in) {
  const double c1 = in.ground_effect * p.c1;
  return NewtonLane(p.c0, c1, p.mu, p.mu_z,
                    p.path == Path::NewtonClimb ? upper_bound<false>(p.c0, c1, p.mu, p.mu_z)
                                                : upper_bound<true>(p.c0, c1, p.mu, p.mu_z));
}

// A solution in the rotor's own terms: the mirror turned back.
ThrustInflow unmirrored(const ThrustInflow& t, const ThrustProblem& p) {
  return {p.sign * t.thrust_coefficient, p.sign * t.lambda_0};
}
ThrustInflow result(const NewtonLane& lane, const ThrustProblem& p, const BladeInputs& in) {
  return unmirrored(from_ground_effect(lane.result(), in.ground_effect), p);
}

ThrustInflow solve(const ThrustProblem& p, const BladeInputs& in) {
  return p.by_newton() ? result(solved(lane(p, in)), p, in)
                       : unmirrored(solve_in_descent(p.c0, p.c1, p.mu, p.mu_z, in.ground_effect), p);
}

}  // namespace

ThrustInflow solve_thrust_and_inflow(const BladeParameters& b, BladeInputs in) { return solve(thrust_problem(b, in), in); }

std::array<ThrustInflow, 2> solve_thrust_and_inflow(const BladeParameters& b0, const BladeInputs& in0,
                                                    const BladeParameters& b1, const BladeInputs& in1) {
  const ThrustProblem p0 = thrust_problem(b0, in0), p1 = thrust_problem(b1, in1);
  if (!(p0.by_newton() && p1.by_newton())) return {solve(p0, in0), solve(p1, in1)};
  // Each lane takes the steps it would alone (at most kMaxNewtonSteps, each stopping at its own
  // test), so each result is its single solution's to the bit.
  NewtonLane l0 = lane(p0, in0), l1 = lane(p1, in1);
  int k = 0;
  for (; k < kMaxNewtonSteps && !l0.done && !l1.done; ++k) {
    l0.step();
    l1.step();
  }
  for (int k0 = k; k0 < kMaxNewtonSteps && !l0.done; ++k0) l0.step();  // the lane still going, alone
  for (int k1 = k; k1 < kMaxNewtonSteps && !l1.done; ++k1) l1.step();
  return {result(l0, p0, in0), result(l1, p1, in1)};
}

double ground_effect_factor(double z_over_r, double mu, double lambda_0) {
  // Far from the ground ((R / 4z)^2 < 0.001, or no ground: an infinite or NaN height), or no
  // downwash to cushion: none.
  if (!(z_over_r < kGroundEffectReach) || !(lambda_0 > 0.0)) return 1.0;
  const double g = 1.0 / (4.0 * std::max(z_over_r, 0.5));
  const double edgewise = mu / lambda_0;
  return 1.0 - g * g / (1.0 + edgewise * edgewise);
}

double profile_drag(const BladeParameters& b, double ct) {
  const double alpha_mean = b.solidity > 0.0 ? 6.0 * ct / (b.solidity * b.lift_slope_per_rad) : 0.0;
  return b.drag_0 + b.drag_1 * alpha_mean + b.drag_2 * alpha_mean * alpha_mean;
}

ShaftCoefficients torque_and_h_force_coefficients(const BladeParameters& b, const BladeInputs& in, double ct,
                                                  double beta_1c) {
  const double delta = profile_drag(b, ct);
  const double mu = std::min(in.mu, kMaxMu);
  const double induced = (b.induced_power_factor * in.lambda_0 - in.mu_z + mu * beta_1c) * ct;
  // The profile drag's own torque (2.155). Its in-plane H force is a force on the hub, which the
  // thrust's tilt pays for in the term above: the two make the classic profile power
  // sigma delta / 8 (1 + 3 mu^2); 1 + 3 mu^2 here as well would pay for the H force twice.
  return {induced + b.solidity * delta / 8.0 * (1.0 + mu * mu), b.solidity * delta * mu / 4.0};
}

}  // namespace fdm::rotor
