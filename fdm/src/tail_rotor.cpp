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
  TailRotorOutput o;
  const double omega = main_omega * p_.gear_ratio;
  constexpr double kMinOmega = 1.0;  // rad/s: a stopped rotor carries no load (as the main rotor)
  if (!(omega > kMinOmega)) return o;
  const Eigen::Vector3d v = c.vel_air_body_mps + c.omega_air_body_rps.cross(p_.hub_body_m);
  const double tip_speed = omega * p_.blades.radius_m;
  // The thrust axis is the rotor's -z: a hub velocity along it is a climb (mu_z < 0).
  const double axial = v.dot(p_.thrust_axis_body);
  const Eigen::Vector3d edgewise = v - axial * p_.thrust_axis_body;
  const rotor::BladeParameters& b = blade_;
  rotor::BladeInputs in;
  in.theta_0_rad = root_pitch_rad(c.controls.yaw);
  const double edge = edgewise.norm();
  in.mu = edge / tip_speed;
  in.mu_z = -axial / tip_speed;
  const rotor::ThrustInflow ti = rotor::solve_thrust_and_inflow(b, in);
  in.lambda_0 = ti.lambda_0;
  const double force_scale = c.air.density_kg_m3 * area_ * tip_speed * tip_speed;
  o.thrust_N = ti.thrust_coefficient * force_scale;
  o.lambda_0 = ti.lambda_0;
  // The profile drag's H force opposes the edgewise flow, as on the main rotor (its power is in
  // the energy balance of the torque through the work the airframe does against it).
  // No flapping: the tilt term of the energy balance vanishes (beta_1c = 0).
  const rotor::ShaftCoefficients shaft = rotor::torque_and_h_force_coefficients(b, in, ti.thrust_coefficient, 0.0);
  const double h = shaft.h_force * force_scale;
  o.loads.force_body_N = o.thrust_N * p_.thrust_axis_body;
  if (edge > 0.0) o.loads.force_body_N -= (h / edge) * edgewise;
  o.loads.moment_body_Nm = p_.hub_body_m.cross(o.loads.force_body_N);
  o.torque_Nm = shaft.torque * force_scale * p_.blades.radius_m;
  o.power_W = o.torque_Nm * omega;
  return o;
}

}  // namespace fdm
