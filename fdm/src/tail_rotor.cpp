#include "fdm/tail_rotor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdm {

TailRotor::TailRotor(const TailRotorParameters& p) : p_(p) {
  rotor::check(p_.blades, "tail rotor");
  if (!(p_.gear_ratio > 0.0)) throw std::invalid_argument("tail rotor: the gear ratio must be positive");
  if (!(p_.thrust_axis_body.norm() > 0.0)) throw std::invalid_argument("tail rotor: the thrust axis is zero");
  p_.thrust_axis_body.normalize();
  blade_ = rotor::blade_parameters(p_.blades, rotor::Rotation::CounterClockwise);
  area_ = rotor::disc_area_m2(p_.blades);
}

double TailRotor::root_pitch_rad(double pedal) const {
  const double t = (std::clamp(pedal, -1.0, 1.0) + 1.0) / 2.0;  // 0 full left .. 1 full right
  return p_.pitch_left_rad + t * (p_.pitch_right_rad - p_.pitch_left_rad) - 0.75 * p_.blades.twist_rad;
}

TailRotorOutput TailRotor::evaluate(const FlightConditions& c, double main_omega) const {
  const Solution x = solution_inputs(c, main_omega);
  if (!x.loaded) return {};
  return output(c, x, rotor::solve_thrust_and_inflow(blade_, x.in));
}

TailRotor::Solution TailRotor::solution_inputs(const FlightConditions& c, double main_omega) const {
  Solution x;
  x.omega_rad_s = main_omega * p_.gear_ratio;
  constexpr double kMinOmega = 1.0;  // rad/s: a stopped rotor carries no load (as the main rotor)
  x.loaded = x.omega_rad_s > kMinOmega;
  if (!x.loaded) return x;
  const Eigen::Vector3d v = c.vel_air_body_mps + c.omega_air_body_rps.cross(p_.hub_body_m);
  const double tip_speed = x.omega_rad_s * p_.blades.radius_m;
  // The thrust axis is the rotor's -z: a hub velocity along it is a climb (mu_z < 0).
  const double axial = v.dot(p_.thrust_axis_body);
  x.edgewise = v - axial * p_.thrust_axis_body;
  x.in.theta_0_rad = root_pitch_rad(c.controls.yaw);
  x.edge_mps = x.edgewise.norm();
  x.in.mu = x.edge_mps / tip_speed;
  x.in.mu_z = -axial / tip_speed;
  return x;
}

TailRotorOutput TailRotor::output(const FlightConditions& c, const Solution& x, rotor::ThrustInflow ti) const {
  TailRotorOutput o;
  const double tip_speed = x.omega_rad_s * p_.blades.radius_m;
  rotor::BladeInputs in = x.in;
  in.lambda_0 = ti.lambda_0;
  const double force_scale = c.air.density_kg_m3 * area_ * tip_speed * tip_speed;
  o.thrust_N = ti.thrust_coefficient * force_scale;
  o.lambda_0 = ti.lambda_0;
  // The profile drag's H force opposes the edgewise flow, as on the main rotor (its power is in
  // the energy balance of the torque through the work the airframe does against it).
  // No flapping: the tilt term of the energy balance vanishes (beta_1c = 0).
  const rotor::ShaftCoefficients shaft = rotor::torque_and_h_force_coefficients(blade_, in, ti.thrust_coefficient, 0.0);
  const double h = shaft.h_force * force_scale;
  o.loads.force_body_N = o.thrust_N * p_.thrust_axis_body;
  if (x.edge_mps > 0.0) o.loads.force_body_N -= (h / x.edge_mps) * x.edgewise;
  o.loads.moment_body_Nm = p_.hub_body_m.cross(o.loads.force_body_N);
  o.torque_Nm = shaft.torque * force_scale * p_.blades.radius_m;
  o.power_W = o.torque_Nm * x.omega_rad_s;
  return o;
}

}  // namespace fdm
