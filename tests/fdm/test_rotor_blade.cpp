// Blade element thrust and flapping (spec 2.95-2.205): the closed forms checked against a direct
// numerical integration of the blade element and of the flapping moment balance, for both
// directions of rotation, and the signs the issue names.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "fdm/blade_element.h"
#include "fdm/rotor_frames.h"

namespace fdm::rotor {
namespace {

BladeParameters blade(Rotation r = Rotation::CounterClockwise) {
  BladeParameters b;
  b.rotation = r;
  b.solidity = 0.032;
  b.tip_loss = 0.97;
  b.twist_rad = -0.12;
  b.lock_number = 5.0;
  return b;
}

BladeInputs forward_flight() {
  BladeInputs in;
  in.theta_0_rad = 0.16;
  in.mu = 0.22;
  in.mu_z = -0.012;
  in.lambda_0 = 0.006;
  in.lambda_1c = 0.004;
  in.p_bar = 0.003;
  in.q_bar = -0.002;
  in.weight_term = 0.004;
  return in;
}

struct Harmonics {
  double mean = 0.0, cos = 0.0, sin = 0.0;
};

// The integrands of (2.133) and (2.176) in normalized form (x = r / R, velocities / Omega R), with
// U_P from (2.124)/(2.126) plus the twist and Glauert's term; d = +1 counter-clockwise, -1 clockwise.
struct Element {
  const BladeParameters& b;
  const BladeInputs& in;
  const Flapping& f;
  double d;
  double u_t(double x, double psi) const { return x + in.mu * std::sin(psi); }
  double u_p(double x, double psi) const {
    const double s = std::sin(psi), c = std::cos(psi);
    const double beta = f.beta_0 + f.beta_1c * c + f.beta_1s * s;
    const double beta_dot = -f.beta_1c * s + f.beta_1s * c;  // d beta / d psi
    return (in.mu_z - in.lambda_0) - x * beta_dot - in.mu * beta * c + x * (d * in.p_bar * s + in.q_bar * c) -
           in.lambda_1c * x * c;
  }
  double lift(double x, double psi) const {  // theta U_T^2 + U_P U_T
    const double theta = in.theta_0_rad + b.twist_rad * x;
    return theta * u_t(x, psi) * u_t(x, psi) + u_p(x, psi) * u_t(x, psi);
  }
};

// Gauss-Legendre on [0, B] (8 points: exact for the polynomials in x here, of degree <= 4) and the
// trapezoidal rule in azimuth (exact for trigonometric polynomials below its 64 points).
template <class F>
Harmonics integrate(double B, F&& integrand) {
  static constexpr double kX[] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                                  0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
  static constexpr double kW[] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                                  0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  constexpr int kAzimuths = 64;
  Harmonics h;
  for (int k = 0; k < kAzimuths; ++k) {
    const double psi = 2.0 * std::numbers::pi * k / kAzimuths;
    double radial = 0.0;
    for (int i = 0; i < 8; ++i) radial += kW[i] * B / 2.0 * integrand(B / 2.0 * (kX[i] + 1.0), psi);
    h.mean += radial / kAzimuths;
    h.cos += 2.0 * radial * std::cos(psi) / kAzimuths;
    h.sin += 2.0 * radial * std::sin(psi) / kAzimuths;
  }
  return h;
}

class BladeBothRotations : public ::testing::TestWithParam<Rotation> {};

TEST_P(BladeBothRotations, ThrustIsTheIntegratedBladeElement) {
  // (2.134): C_T = sigma a / 2 * mean over psi of the integral over x of (theta U_T^2 + U_P U_T),
  // flapping included: the closed form has no beta_1c term (see blade_element.h), and agrees.
  const BladeParameters b = blade(GetParam());
  const BladeInputs in = forward_flight();
  const Flapping f = flapping(b, in);
  const Element e{b, in, f, GetParam() == Rotation::CounterClockwise ? 1.0 : -1.0};
  const Harmonics h = integrate(b.tip_loss, [&](double x, double psi) { return e.lift(x, psi); });
  EXPECT_NEAR(0.5 * b.solidity * b.lift_slope_per_rad * h.mean, thrust_coefficient(b, in), 1e-12);
}

TEST_P(BladeBothRotations, FlappingBalancesTheHingeMomentsHarmonicByHarmonic) {
  // (2.181)/(2.182): beta'' + beta = gamma/2 * integral of (theta U_T^2 + U_P U_T) x dx
  //   + 2 d p_bar cos psi - 2 q_bar sin psi - g S_B / (J_B Omega^2).
  // With beta = beta_0 + beta_1c cos psi + beta_1s sin psi the left side is beta_0; the mean, cos
  // and sin harmonics of the difference vanish at the closed-form solution (2.200)-(2.205) (all
  // first-harmonic products are kept; only the 2nd and 3rd harmonics are neglected).
  const Rotation r = GetParam();
  const BladeParameters b = blade(r);
  const BladeInputs in = forward_flight();
  const Flapping f = flapping(b, in);
  const double d = r == Rotation::CounterClockwise ? 1.0 : -1.0;
  const Element e{b, in, f, d};
  const Harmonics aero = integrate(b.tip_loss, [&](double x, double psi) { return x * e.lift(x, psi); });
  const double g = b.lock_number;
  EXPECT_NEAR(g / 2.0 * aero.mean - in.weight_term - f.beta_0, 0.0, 1e-12);
  EXPECT_NEAR(g / 2.0 * aero.cos + 2.0 * d * in.p_bar, 0.0, 1e-12);
  EXPECT_NEAR(g / 2.0 * aero.sin - 2.0 * in.q_bar, 0.0, 1e-12);
}

TEST_P(BladeBothRotations, ForwardFlightWithoutCyclicTiltsTheDiscBack) {
  // No body rates, no cyclic (the control axes are the shaft's): the advancing blade's lift
  // raises the front of the disc, beta_1c < 0 (psi = 0 downwind), and the normal leans aft.
  BladeInputs in = forward_flight();
  in.p_bar = in.q_bar = 0.0;
  const Flapping f = flapping(blade(GetParam()), in);
  EXPECT_LT(f.beta_1c, -0.01);
  EXPECT_LT(disc_normal_up(f, GetParam()).x(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Rotor, BladeBothRotations, ::testing::Values(Rotation::CounterClockwise, Rotation::Clockwise));

TEST(RotorBlade, ClockwiseIsTheMirrorImageOfCounterClockwise) {
  // Mirrored in the x-z plane a counter-clockwise rotor turns clockwise and the roll rate changes
  // sign; the flapping coefficients are the same (psi runs the other way), and the disc leans to
  // the mirrored side.
  BladeInputs in = forward_flight();
  const Flapping ccw = flapping(blade(Rotation::CounterClockwise), in);
  const double ct_ccw = thrust_coefficient(blade(Rotation::CounterClockwise), in);
  in.p_bar = -in.p_bar;
  const Flapping cw = flapping(blade(Rotation::Clockwise), in);
  EXPECT_DOUBLE_EQ(ct_ccw, thrust_coefficient(blade(Rotation::Clockwise), in));
  EXPECT_DOUBLE_EQ(ccw.beta_0, cw.beta_0);
  EXPECT_DOUBLE_EQ(ccw.beta_1c, cw.beta_1c);
  EXPECT_DOUBLE_EQ(ccw.beta_1s, cw.beta_1s);
  const Eigen::Vector3d n_ccw = disc_normal_up(ccw, Rotation::CounterClockwise);
  const Eigen::Vector3d n_cw = disc_normal_up(cw, Rotation::Clockwise);
  EXPECT_DOUBLE_EQ(n_ccw.x(), n_cw.x());
  EXPECT_DOUBLE_EQ(n_ccw.y(), -n_cw.y());
  EXPECT_DOUBLE_EQ(n_ccw.z(), n_cw.z());
}

TEST(RotorBlade, InHoverTheDiscLagsTheShaftsRotation) {
  // A nose-up pitch rate leaves the disc behind, tilted forward relative to the shaft
  // (beta_1c > 0: the downwind blade up); a right roll leaves it tilted left for the
  // counter-clockwise rotor (beta_1s > 0 raises the blade at psi = 90 deg, on the right).
  BladeInputs in;
  in.theta_0_rad = 0.15;
  in.lambda_0 = 0.035;
  in.q_bar = 0.01;
  EXPECT_GT(flapping(blade(), in).beta_1c, 0.0);
  in.q_bar = 0.0;
  in.p_bar = 0.01;
  const Flapping f = flapping(blade(), in);
  EXPECT_GT(f.beta_1s, 0.0);
  EXPECT_LT(disc_normal_up(f, Rotation::CounterClockwise).y(), 0.0);
}

TEST(RotorBlade, HoverTorqueIsInducedPlusProfile) {
  // mu = 0: C_Q = kappa lambda_0 C_T + sigma delta / 8, the classic hover power.
  BladeParameters b = blade();
  b.drag_0 = 0.009;
  b.induced_power_factor = 1.15;
  BladeInputs in;
  in.theta_0_rad = 0.15;
  const ThrustInflow ti = solve_thrust_and_inflow(b, in);
  in.lambda_0 = ti.lambda_0;
  const double expected = 1.15 * ti.lambda_0 * ti.thrust_coefficient + b.solidity * 0.009 / 8.0;
  EXPECT_NEAR(torque_and_h_force_coefficients(b, in, ti.thrust_coefficient, 0.0).torque, expected, 1e-15);
}

}  // namespace
}  // namespace fdm::rotor
