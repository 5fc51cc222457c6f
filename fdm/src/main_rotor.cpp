#include "fdm/main_rotor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "fdm/induced_velocity.h"
#include "fdm/rotor_frames.h"
#include "fdm/terrain.h"

namespace fdm {
namespace {

constexpr double kG0 = 9.80665;
// Below this rotor speed the blades are taken as stalled-out and unloaded (a stopped rotor on the
// ground): the normalized quantities divide by Omega R.
constexpr double kMinOmega = 1.0;  // rad/s

// A swashplate tilt for a stick input in -1..1 with different travels either way.
double cyclic_tilt(double input, double negative_travel, double positive_travel) {
  return std::clamp(input, -1.0, 1.0) * (input >= 0.0 ? positive_travel : negative_travel);
}

}  // namespace

MainRotor::MainRotor(const MainRotorParameters& p) : p_(p) {
  rotor::check(p_.blades, "main rotor");
  if (!(p_.blade_flap_inertia_kgm2 > 0.0)) throw std::invalid_argument("main rotor: the blade inertia must be positive");
  area_ = rotor::disc_area_m2(p_.blades);
  blade_ = rotor::blade_parameters(p_.blades, p_.rotation);
  const double r2 = p_.blades.radius_m * p_.blades.radius_m;
  lock_per_density_ = p_.blades.lift_slope_per_rad * p_.blades.chord_m * r2 * r2 / p_.blade_flap_inertia_kgm2;
  rotor_from_body_ = rotor::rotor_from_body(p_.shaft_tilt_rad);
  const double up = p_.rotation == rotor::Rotation::CounterClockwise ? 1.0 : -1.0;
  spin_axis_body_ = -up * rotor_from_body_.row(2).transpose();  // counter-clockwise from above: up the shaft
}

bool MainRotor::within_ground_effect_reach(const FlightConditions& c) const {
  if (c.terrain == nullptr) return false;
  // Above the highest ground by the ground effect's reach (8 R, where its factor is 1) with 1 m to
  // spare (the Earth's curvature over the hub's offset, many times over), the factor is 1 without
  // a terrain query. The hub's depth below the body origin is the down row of T_ned_from_body.
  const double hub_down_m = c.T_body_from_ned.col(2).dot(p_.hub_body_m);
  return c.position.height_m - hub_down_m <=
         c.terrain->highest_elevation_m() + rotor::kGroundEffectReach * p_.blades.radius_m + 1.0;
}

double MainRotor::hub_height_m(const FlightConditions& c) const {
  if (c.terrain == nullptr) return std::numeric_limits<double>::infinity();
  const Geodetic hub = geodetic_at_offset(c, c.T_body_from_ned.transpose() * p_.hub_body_m);
  return hub.height_m - c.terrain->at(hub).elevation_m;
}

double MainRotor::root_pitch_rad(double collective) const {
  const double at75 = p_.collective_min_rad + std::clamp(collective, 0.0, 1.0) * (p_.collective_max_rad - p_.collective_min_rad);
  return at75 - 0.75 * p_.blades.twist_rad;
}

MainRotorOutput MainRotor::evaluate(const FlightConditions& c, double omega) const {
  const Solution x = solution_inputs(c, omega);
  if (!x.loaded) return unloaded();
  return output(c, omega, x, rotor::solve_thrust_and_inflow(x.blade, x.in));
}

MainRotorOutput MainRotor::unloaded() const {
  MainRotorOutput o;
  o.spin_axis_body = spin_axis_body_;
  return o;
}

void MainRotor::tilts(const Controls& c, double& back, double& right) const {
  back = cyclic_tilt(c.pitch, p_.cyclic_forward_rad, p_.cyclic_aft_rad);
  right = cyclic_tilt(c.roll, p_.cyclic_left_rad, p_.cyclic_right_rad);
}

MainRotor::Swashplate MainRotor::swashplate(const Controls& c) const {
  Swashplate s;
  tilts(c, s.back_rad, s.right_rad);
  s.trig = rotor::tilt_trig(s.back_rad, s.right_rad);
  return s;
}

MainRotor::Solution MainRotor::solution_inputs(const FlightConditions& c, double omega) const {
  return solution_inputs(c, omega, swashplate(c.controls));
}

MainRotor::Solution MainRotor::solution_inputs(const FlightConditions& c, double omega, const Swashplate& s) const {
  Solution x;
  x.loaded = omega > kMinOmega;
  if (!x.loaded) return x;

  // Hub velocity and body rates, body -> rotor -> control -> control-wind (2.101)-(2.108).
  const Eigen::Vector3d v_hub_b = c.vel_air_body_mps + c.omega_air_body_rps.cross(p_.hub_body_m);
  const Eigen::Matrix3d control_from_body = rotor::control_from_body(s.trig, rotor_from_body_);
  x.wind_from_body = rotor::wind_from_body(Eigen::Vector3d(control_from_body * v_hub_b), control_from_body);
  const Eigen::Vector3d v_cw = x.wind_from_body * v_hub_b;
  const Eigen::Vector3d w_cw = x.wind_from_body * c.omega_air_body_rps;

  const double tip_speed = omega * p_.blades.radius_m;
  x.blade = blade_;
  x.blade.lock_number = c.air.density_kg_m3 * lock_per_density_;
  rotor::BladeInputs& in = x.in;
  in.theta_0_rad = root_pitch_rad(c.controls.collective);
  in.mu = std::max(v_cw.x(), 0.0) / tip_speed;
  in.mu_z = v_cw.z() / tip_speed;
  in.p_bar = w_cw.x() / omega;
  in.q_bar = w_cw.y() / omega;
  in.weight_term = kG0 * p_.blade_first_moment_kgm / (p_.blade_flap_inertia_kgm2 * omega * omega);
  return x;
}

MainRotorOutput MainRotor::output(const FlightConditions& c, double omega, const Solution& x,
                                  rotor::ThrustInflow ti) const {
  MainRotorOutput o = unloaded();
  const rotor::RotorBlades& blades = p_.blades;
  const double tip_speed = omega * blades.radius_m;
  const double rho = c.air.density_kg_m3;
  const rotor::BladeParameters& b = x.blade;
  rotor::BladeInputs in = x.in;
  // Near the ground: the factor from the inflow out of ground effect, then the solution again.
  in.ground_effect = within_ground_effect_reach(c)
                         ? rotor::ground_effect_factor(hub_height_m(c) / blades.radius_m, in.mu, ti.lambda_0)
                         : 1.0;
  if (in.ground_effect < 1.0) ti = rotor::solve_thrust_and_inflow(b, in);
  in.lambda_0 = ti.lambda_0;
  in.lambda_1c = rotor::glauert_lambda_1c(ti.lambda_0, in.mu, in.mu_z);
  o.flapping = rotor::flapping(b, in);

  const double force_scale = rho * area_ * tip_speed * tip_speed;
  o.thrust_coefficient = ti.thrust_coefficient;
  o.thrust_N = ti.thrust_coefficient * force_scale;
  o.lambda_0 = ti.lambda_0, o.lambda_1c = in.lambda_1c, o.mu = in.mu, o.mu_z = in.mu_z;
  const rotor::ShaftCoefficients shaft =
      rotor::torque_and_h_force_coefficients(b, in, ti.thrust_coefficient, o.flapping.beta_1c);
  const double h = shaft.h_force * force_scale;
  const Eigen::Vector3d f_cw = o.thrust_N * rotor::disc_normal_up(o.flapping, p_.rotation) - h * Eigen::Vector3d::UnitX();
  o.loads.force_body_N = x.wind_from_body.transpose() * f_cw;
  o.loads.moment_body_Nm = p_.hub_body_m.cross(o.loads.force_body_N);
  o.torque_Nm = shaft.torque * force_scale * blades.radius_m;
  o.power_W = o.torque_Nm * omega;
  return o;
}

}  // namespace fdm
