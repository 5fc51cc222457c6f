#pragma once
// Blade element theory of a rotor in its control-wind axes (spec 2.95-2.205), closed form:
// thrust and torque coefficients and the first-harmonic flapping of a centrally hinged (or
// teetering) blade, for both directions of rotation.
//
// Conventions (spec): psi = 0 with the blade pointing downwind (along -x of the control-wind
// axes), increasing with the rotation, so that psi = 90 deg is the advancing blade for either
// direction; flapping positive up, beta = beta_0 + beta_1c cos psi + beta_1s sin psi (2.138);
// lambda = (w_cw - v_i) / (Omega R) (2.122), w_cw down positive.
//
// Derived here again from (2.117)-(2.126) and (2.163)-(2.182), with a linear twist
// theta(x) = theta_0 + x theta_tw (x = r / R) and the Glauert term lambda_1c x cos psi in U_P
// (the spec has neither). Where the result differs from the spec's printed forms, and why:
//  - (2.148)/(2.149) carry a term beta_1c B mu / 4 that does not survive the azimuth average: the
//    -beta_dot r U_T term gives +mu beta_1c x / 2 and the -mu beta cos psi U_T term -mu beta_1c x / 2;
//    they cancel (in the no-feathering plane the thrust has no flapping term, Bramwell's
//    Helicopter Dynamics, 2nd ed., eq. 4.15). Dropped.
//  - (2.184) lacks the factor r of the moment arm in its integral ((2.183) has it); its expansion
//    is that of the moment (with r). (2.201)-(2.205) follow from it and agree with our derivation:
//    the body rate p enters with the sign of the rotation direction (d = +1 counter-clockwise seen
//    from above, -1 clockwise), q the same for both, in beta_0, beta_1c and beta_1s.
//  - The torque: (2.159)-(2.162) are replaced by the energy balance in the tip-path plane,
//    C_Q = (kappa lambda_0 - mu_z + mu beta_1c) C_T + sigma delta / 8 (1 + mu^2), with the
//    inflow relative to the tip-path plane (lambda_TPP = lambda - mu beta_1c), the induced-power
//    factor kappa for the non-ideal wake, and the profile drag's torque (2.155). The profile drag's
//    in-plane H force (sigma delta mu / 4) acts on the hub; the thrust's tilt overcomes it, so the
//    propulsive term carries its power (sigma delta mu^2 / 4), and the profile power in all is the
//    classic sigma delta / 8 (1 + 3 mu^2): Leishman, Principles of Helicopter Aerodynamics, 2nd ed.,
//    ch. 5 (power in forward flight), Johnson, Helicopter Theory, ch. 5.
//  - The profile drag (2.98) reads delta_0 + delta_2 C_T^2; with C_T ~ 0.003 the second term is
//    negligible for any reasonable delta_2. We read it as a polynomial in the blade's mean angle of
//    attack alpha_m = 6 C_T / (sigma a): delta = delta_0 + delta_1 alpha_m + delta_2 alpha_m^2.

#include <array>

namespace fdm::rotor {

enum class Rotation { CounterClockwise, Clockwise };  // seen from above (from -z of the rotor axes)

struct BladeParameters {
  Rotation rotation = Rotation::CounterClockwise;
  double lift_slope_per_rad = 5.73;   // a
  double solidity = 0.0;              // sigma = N_b c / (pi R)
  double tip_loss = 0.97;             // B
  double twist_rad = 0.0;             // theta_tw, tip minus root (negative: washout)
  double lock_number = 0.0;           // gamma = rho a c R^4 / J_B (at the current density)
  double drag_0 = 0.0, drag_1 = 0.0, drag_2 = 0.0;  // delta_0, delta_1, delta_2
  double induced_power_factor = 1.0;  // kappa
};

/// A rotor's blades as its file describes them (main and tail rotors alike).
struct RotorBlades {
  double radius_m = 0.0;
  int count = 2;
  double chord_m = 0.0;
  double lift_slope_per_rad = 5.73;
  double tip_loss = 0.97;
  double twist_rad = 0.0;
  double drag_0 = 0.0, drag_1 = 0.0, drag_2 = 0.0;
  double induced_power_factor = 1.0;
};
/// Throws std::invalid_argument naming `what` (e.g. "main rotor") for a non-physical value.
void check(const RotorBlades& blades, const char* what);
double disc_area_m2(const RotorBlades& blades);
/// The closed forms' parameters; the Lock number is the caller's (it needs the blade's inertia).
BladeParameters blade_parameters(const RotorBlades& blades, Rotation r, double lock_number = 0.0);

/// The normalized flight state of a rotor in its control-wind axes.
struct BladeInputs {
  double theta_0_rad = 0.0;  // collective pitch at the root (x = 0)
  double mu = 0.0;           // u_cw / (Omega R) >= 0
  double mu_z = 0.0;         // w_cw / (Omega R), down positive
  double lambda_0 = 0.0;     // uniform induced inflow, down positive
  double lambda_1c = 0.0;    // Glauert's longitudinal inflow gradient
  double p_bar = 0.0, q_bar = 0.0;  // p_cw / Omega, q_cw / Omega
  double weight_term = 0.0;  // g S_B / (J_B Omega^2)
  double ground_effect = 1.0;  // the induced velocity's factor near the ground (1: out of ground effect)
};

struct Flapping {
  double beta_0 = 0.0, beta_1c = 0.0, beta_1s = 0.0;
};

/// C_T for a given inflow: linear in lambda_0, C_T = c0 + c1 lambda_0 (the solver's form). The
/// roll rate adds d p_bar mu B^2 / 4 inside the bracket (the spec neglects the body rates here).
double thrust_coefficient(const BladeParameters& b, const BladeInputs& in);
double thrust_coefficient_slope(const BladeParameters& b);  // c1 = dC_T / dlambda_0 < 0
Flapping flapping(const BladeParameters& b, const BladeInputs& in);
/// Cheeseman and Bennett's ground effect (ARC R&M 3021, 1955; Leishman, Principles of Helicopter
/// Aerodynamics, 2nd ed., sec. 13.2): the rotor's image below the ground, a source, slows its inflow
/// by k = 1 - (R / 4z)^2 / (1 + (mu / lambda_0)^2) at hub height z; at constant thrust the induced
/// power falls by that factor, at constant power the thrust rises by 1 / k. Held at z >= R / 2
/// (the source model fails as z nears R / 4, below any skid height); 1 above 8 R.
double ground_effect_factor(double height_over_radius, double mu, double lambda_0);
/// The height over the radius from which ground_effect_factor is 1.
inline constexpr double kGroundEffectReach = 8.0;
/// The thrust and the uniform inflow that agree with each other: lambda_0 = uniform_inflow(C_T(lambda_0))
/// (induced_velocity.h), C_T linear in lambda_0. lambda_0 - uniform_inflow(C_T(lambda_0)) increases
/// strictly (C_T falls as lambda_0 grows), so the root is unique. Where (2.90) holds alone at every
/// thrust the solution can have (climb and level flight, and descent beyond the vortex ring's reach:
/// axial weight 0 at the thrust of zero inflow) the two are one equation, solved by a safeguarded
/// Newton from an upper bound (blade_element.cpp proves the bracket and the uniqueness); a negative
/// thrust is solved as its mirror image. Elsewhere (the vortex ring and its blend) the root is
/// bracketed by 0 and the inflow at lambda_0 = 0 and found by Newton's steps on the nested residual
/// (with uniform_inflow's slope, descent_inflow) where they stay in the bracket and shrink, the
/// Illinois variant of regula falsi's otherwise (at most 60 steps). The paths agree to their
/// tolerances (1e-14 and 1e-12 in lambda_0), not bit for bit. In ground effect the inflow is
/// in.ground_effect times uniform_inflow.
struct ThrustInflow {
  double thrust_coefficient = 0.0;
  double lambda_0 = 0.0;
};
ThrustInflow solve_thrust_and_inflow(const BladeParameters& b, BladeInputs in);
/// Two rotors' solutions at once (a helicopter's main and tail rotor): each is its own call's above
/// to the bit. Where both take a Newton path their iterations run in one loop, a
/// step of each per pass, so that the processor overlaps the two serial chains of square roots
/// and divisions instead of running one after the other.
std::array<ThrustInflow, 2> solve_thrust_and_inflow(const BladeParameters& b0, const BladeInputs& in0,
                                                    const BladeParameters& b1, const BladeInputs& in1);
/// delta at this thrust.
double profile_drag(const BladeParameters& b, double thrust_coefficient);
/// C_Q from the energy balance (see above), with the flapping of this state, and the profile
/// drag's in-plane H force coefficient, sigma delta mu / 4 (aft in control-wind axes): one profile
/// drag delta for the two.
struct ShaftCoefficients {
  double torque = 0.0;   // C_Q
  double h_force = 0.0;  // sigma delta mu / 4
};
ShaftCoefficients torque_and_h_force_coefficients(const BladeParameters& b, const BladeInputs& in,
                                                  double thrust_coefficient, double beta_1c);

}  // namespace fdm::rotor
