#pragma once
// Induced velocity of a rotor by momentum theory (spec 2.5.4, 2.63-2.94), normalized by the tip
// speed: lambda_i = v_i / (Omega R), positive down through the disc for positive thrust.
//
// Sign convention of the inputs: mu_x >= 0 is the in-plane (edgewise) speed, mu_z the hub's
// velocity along the shaft's z axis (down positive, so a descent is mu_z > 0), as in (2.86)-(2.87).
//
// Regions (axial flight, mu_x = 0), with lambda_h = sqrt(C_T / 2) (2.76):
//  - climb and hover, mu_z <= 0: (2.78) with mu_C = -mu_z;
//  - vortex ring, 0 < mu_z < 2 lambda_h: Young's linear approximation (2.80)-(2.81). The spec's
//    bounds are printed with the wrong sign ("0 <= mu_D <= -1.5 lambda_h"): with mu_D = mu_z >= 0
//    they read 0 <= mu_D <= 1.5 lambda_h and 1.5 lambda_h < mu_D <= 2 lambda_h, and only so are the
//    three pieces continuous (1 at hover, 2.5 at 1.5, 1 at 2 lambda_h, where (2.79) starts at 1);
//  - windmill brake, mu_z >= 2 lambda_h: (2.79).
// Forward flight: (2.90), lambda = C_T / (2 sqrt(mu_x^2 + (mu_z - lambda)^2)), solved for its
// largest root (the normal working state where it exists) by a Newton iteration safeguarded by
// bisection on a bracket that always holds a root: at most 60 steps, never NaN. In descent at low
// advance ratio the momentum solution is not valid (vortex ring) and not even unique: (2.90) has
// three roots below about 0.64 lambda_h of edgewise speed, and its largest root jumps where two of
// them merge. There the axial model holds alone, up to 0.75 lambda_h, and is blended into (2.90)
// by a smoothstep that reaches (2.90) alone at 2 lambda_h (an engineering choice: the vortex ring
// disappears once the edgewise speed is about twice the hover induced velocity, Leishman,
// Principles of Helicopter Aerodynamics, 2nd ed., sec. 2.14). With edgewise speed the axial
// model's pieces are scaled by the inflow of level flight at that speed, (2.90) at mu_z = 0, in
// place of lambda_h: both models then agree at mu_z = 0, so the inflow is continuous from climb to
// descent at any edgewise speed (scaled by lambda_h, the axial model jumped to the hover inflow at
// the first sign of descent, a fifth of lambda_h at mu_x = lambda_h; no trim in sideward flight).
// Negative thrust is the mirror image: lambda_i(-C_T, mu_x, mu_z) = -lambda_i(C_T, mu_x, -mu_z).

namespace fdm::rotor {

/// lambda_h of (2.76), signed like the thrust.
double hover_inflow(double thrust_coefficient);
/// Axial flight (climb, vortex ring, windmill brake), C_T >= 0.
double axial_inflow(double thrust_coefficient, double mu_z);
/// (2.90) at mu_z = 0 in closed form, C_T >= 0: lambda^2 = (sqrt(mu_x^4 + 4 lambda_h^4) - mu_x^2) / 2.
double level_flight_inflow(double thrust_coefficient, double mu_x);
/// (2.90) alone, C_T >= 0: the largest root of 2 lambda sqrt(mu_x^2 + (mu_z - lambda)^2) = C_T.
double forward_flight_inflow(double thrust_coefficient, double mu_x, double mu_z);
/// The same root from `guess` (the root at a nearby thrust, as an iteration on the thrust has it)
/// instead of from its upper bound, where (2.90) has one root only: in climb (mu_z <= 0) and where
/// 4 mu_x^2 > C_T (mu_x > lambda_h / sqrt 2, which the blend below always has). Elsewhere, or with
/// a guess outside the root's bracket, the guess is not used. Equal to the above to the iteration's
/// tolerance (1e-13 C_T of (2.90)'s residual), not bit for bit.
double forward_flight_inflow(double thrust_coefficient, double mu_x, double mu_z, double guess);
/// The uniform inflow for any flight state and thrust (the regions combined as above).
double uniform_inflow(double thrust_coefficient, double mu_x, double mu_z);
/// uniform_inflow in descent with its derivative in C_T, for an iteration on the thrust
/// (blade_element.cpp): (2.90)'s root started from `forward_root` where the blend needs it, and
/// `forward_root` set to the root found. Not a number for the slope in climb or at C_T <= 0; infinite
/// at the windmill brake state's corner (mu_z = 2 l_f).
struct InflowSlope {
  double inflow, slope_per_ct;
};
InflowSlope descent_inflow(double thrust_coefficient, double mu_x, double mu_z, double& forward_root);
/// The axial model's weight in descent at this thrust (C_T >= 0) and edgewise speed: 1 up to
/// 0.75 lambda_h, 0 from 2 lambda_h on. It does not rise as the thrust falls: where it is 0 at
/// C_T, it is 0 at every smaller thrust, and uniform_inflow is (2.90) alone there.
double vortex_ring_weight(double thrust_coefficient, double mu_x);

/// Glauert's non-uniform inflow (2.91)-(2.94): lambda_i(r, psi) = lambda_0 + (r/R) lambda_1c cos psi.
struct GlauertInflow {
  double lambda_0 = 0.0;
  double lambda_1c = 0.0;
  double wake_skew_rad = 0.0;  // chi of (2.94): 0 in axial flight, pi/2 edgewise
};
GlauertInflow glauert_inflow(double lambda_0, double mu_x, double mu_z);
/// glauert_inflow(...).lambda_1c alone: the rotor's evaluation needs no wake skew angle (its atan2).
double glauert_lambda_1c(double lambda_0, double mu_x, double mu_z);

}  // namespace fdm::rotor
