#include "fdm/propulsion_unit.h"

#include <algorithm>
#include <stdexcept>

#include "fdm/units.h"

namespace fdm {

PropulsionUnit::PropulsionUnit(PistonEngine engine, FixedPitchPropeller propeller, PropulsionUnitParameters p)
    : engine_(std::move(engine)), propeller_(std::move(propeller)), p_(p) {
  if (!(p_.shaft_inertia_kgm2 > 0.0)) throw std::invalid_argument("propulsion unit: the shaft inertia must be positive");
  if (!(p_.gear_ratio > 0.0)) throw std::invalid_argument("propulsion unit: the gear ratio must be positive");
  if (!(p_.axis_body.norm() > 0.0)) throw std::invalid_argument("propulsion unit: the thrust axis is zero");
  p_.axis_body.normalize();
}

PistonEngineInputs PropulsionUnit::engine_inputs(const Controls& c, bool running) const {
  PistonEngineInputs in;
  in.throttle = c.throttle;
  in.mixture = c.mixture;
  in.magnetos = c.magnetos <= 0 ? Magnetos::Off
                : c.magnetos == 1 ? Magnetos::Left
                : c.magnetos == 2 ? Magnetos::Right
                                  : Magnetos::Both;
  in.running = running;
  in.starter = c.starter;
  return in;
}

void PropulsionUnit::initialize(std::span<double> x, std::span<double> d) const {
  x[0] = p_.initial_omega_rad_s;
  d[0] = p_.initially_running ? 1.0 : 0.0;
}

void PropulsionUnit::initialize_in_flight(std::span<double> x, std::span<double> d) const {
  x[0] = 0.85 * engine_.parameters().rated_omega_rad_s;
  d[0] = 1.0;
}

PropulsionUnit::Output PropulsionUnit::evaluate(const FlightConditions& c, double omega_engine, bool running) const {
  Output o;
  o.engine = engine_.evaluate(engine_inputs(c.controls, running), omega_engine, c.air);
  const double axial_mps = c.vel_air_body_mps.dot(p_.axis_body);
  o.propeller = propeller_.evaluate(omega_engine / p_.gear_ratio, axial_mps, c.air);
  return o;
}

ForcesMoments PropulsionUnit::compute_with_state(const FlightConditions& c, std::span<const double> x,
                                                 std::span<const double> d, std::span<double> x_dot) const {
  const double omega = x[0];
  const Output o = evaluate(c, omega, d[0] > 0.5);
  // Torque balance on the shaft, referred to the engine: the propeller's torque divides by the ratio.
  x_dot[0] = (o.engine.shaft_torque_Nm - o.propeller.torque_Nm / p_.gear_ratio) / p_.shaft_inertia_kgm2;

  ForcesMoments f;
  f.force_body_N = o.propeller.thrust_N * p_.axis_body;
  const Eigen::Vector3d spin_axis = p_.rotation_sense * p_.axis_body;
  const Eigen::Vector3d h_prop = p_.propeller_inertia_kgm2 * (omega / p_.gear_ratio) * spin_axis;
  f.moment_body_Nm = p_.hub_body_m.cross(f.force_body_N)       // thrust off the reference point
                     - o.engine.shaft_torque_Nm * spin_axis     // reaction of the engine torque
                     - c.omega_inertial_body_rps.cross(h_prop); // gyroscopic moment of the propeller
  return f;
}

void PropulsionUnit::update(const FlightConditions& c, std::span<const double> x, std::span<double> d, double) const {
  const double omega = x[0];
  const bool running = d[0] > 0.5;
  const bool sparks = c.controls.magnetos > 0;
  const bool burns = engine_.burns(c.controls.mixture, c.air.density_kg_m3);
  if (running)
    d[0] = sparks && burns && omega >= p_.stall_omega_rad_s ? 1.0 : 0.0;
  else
    d[0] = sparks && burns && omega > p_.catch_omega_rad_s ? 1.0 : 0.0;
}

double PropulsionUnit::fuel_flow_kg_s(const FlightConditions& c, std::span<const double> x,
                                      std::span<const double> d) const {
  return engine_.evaluate(engine_inputs(c.controls, d[0] > 0.5), x[0], c.air).fuel_flow_kg_s;  // as evaluate()'s
}

void PropulsionUnit::read(const FlightConditions& c, std::span<const double> x, std::span<const double> d,
                          ComponentReadings& readings) const {
  const bool running = d[0] > 0.5;
  const Output o = evaluate(c, x[0], running);
  if (readings.engine_rpm == 0.0) readings.engine_rpm = x[0] / units::rpm_rad_s;
  readings.engine_power_W += o.engine.net_power_W;
  readings.manifold_pressure_Pa = std::max(readings.manifold_pressure_Pa, o.engine.manifold_pressure_Pa);
  readings.fuel_flow_kg_s += o.engine.fuel_flow_kg_s;
  readings.engines_running += running ? 1 : 0;
}

}  // namespace fdm
