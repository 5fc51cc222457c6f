#include "fdm/simulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fdm {

RigidBodyState initial_state(const InitialConditions& ic, const Environment& env) {
  RigidBodyState s;
  s.pos_ecef_m = env.earth.ellipsoid.to_ecef(ic.position);
  const Eigen::Matrix3d T_ned_from_ecef =
      Ellipsoid::dcm_ned_from_ecef(ic.position.latitude_rad, ic.position.longitude_rad);
  const Eigen::Quaterniond q_ned_from_ecef(T_ned_from_ecef.transpose());  // active ECEF -> NED
  const Eigen::Quaterniond q_body_in_ned = quaternion_from_euler(ic.attitude);
  s.att_ecef = (q_ned_from_ecef * q_body_in_ned).normalized();
  const Eigen::Matrix3d T_body_from_ned = dcm_body_from_reference(ic.attitude);
  if (ic.airspeed_mps) {
    const double a = ic.airspeed_angles.alpha_rad, b = ic.airspeed_angles.beta_rad;
    const Eigen::Vector3d air_body =
        *ic.airspeed_mps * Eigen::Vector3d(std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b));
    s.vel_body_mps = air_body + T_body_from_ned * env.wind.wind_ned_mps(ic.position.height_m);
  } else {
    s.vel_body_mps = T_body_from_ned * ic.vel_ned_mps;
  }
  s.omega_body_rps = ic.omega_body_rps;
  return s;
}

Simulation::Simulation(std::shared_ptr<const Vehicle> vehicle, Environment env, InitialConditions ic,
                       double step_s)
    : vehicle_(std::move(vehicle)), env_(std::move(env)), ic_(std::move(ic)), step_s_(step_s) {
  if (!vehicle_) throw std::invalid_argument("simulation: no vehicle");
  if (!(step_s_ > 0.0) || !std::isfinite(step_s_))
    throw std::invalid_argument("simulation: the integration step must be a positive number of seconds");
  reset();
}

void Simulation::reset() {
  step_count_ = 0;
  reposition(ic_);
}

void Simulation::restore(const RigidBodyState& s, std::uint64_t step_count, std::span<const double> discrete,
                         std::span<const double> fuel_kg, const Controls& last_controls) {
  if (s.components.size() != static_cast<Eigen::Index>(vehicle_->continuous_state_count()) ||
      discrete.size() != discrete_.size() || fuel_kg.size() != fuel_kg_.size())
    throw std::invalid_argument("simulation: the moment has " + std::to_string(s.components.size()) + " component, " +
                                std::to_string(discrete.size()) + " discrete states and " +
                                std::to_string(fuel_kg.size()) + " tanks; the vehicle " +
                                std::to_string(vehicle_->continuous_state_count()) + ", " +
                                std::to_string(discrete_.size()) + " and " + std::to_string(fuel_kg_.size()));
  state_ = s;
  conditions_at_state_.reset();
  step_count_ = step_count;
  std::copy(discrete.begin(), discrete.end(), discrete_.begin());
  std::copy(fuel_kg.begin(), fuel_kg.end(), fuel_kg_.begin());
  mass_ = vehicle_->mass_with_fuel(fuel_kg_);  // as burn_fuel() and the vehicle's own loading compute it
  controls_ = last_controls;
}

void Simulation::reposition(const InitialConditions& ic) {
  ic_ = ic;
  state_ = initial_state(ic_, env_);
  conditions_at_state_.reset();
  Vehicle::ComponentStart start = vehicle_->component_start(ic_.in_flight);
  state_.components = ic_.component_states.size() > 0 ? ic_.component_states : start.continuous;
  if (state_.components.size() != start.continuous.size())
    throw std::invalid_argument("simulation: the initial conditions have " + std::to_string(state_.components.size()) +
                                " component states, the vehicle " + std::to_string(start.continuous.size()));
  discrete_ = std::move(start.discrete);
  load_fuel();
}

void Simulation::change_vehicle(std::shared_ptr<const Vehicle> vehicle) {
  if (!vehicle) throw std::invalid_argument("simulation: no vehicle");
  vehicle_ = std::move(vehicle);
  // The new vehicle's components start from their own initial states, its tanks with their
  // initial loading; the rigid body goes on.
  state_.components = vehicle_->initial_continuous_states();
  conditions_at_state_.reset();
  discrete_ = vehicle_->initial_discrete_states();
  load_fuel();
}

RigidBodyDerivative vehicle_derivative(const Vehicle& vehicle, const Environment& env, const RigidBodyState& s,
                                       const Controls& controls, std::span<const double> discrete) {
  return vehicle_derivative(vehicle, vehicle.mass(), env, s, controls, discrete);
}

RigidBodyDerivative vehicle_derivative(const Vehicle& vehicle, const MassProperties& mass, const Environment& env,
                                       const RigidBodyState& s, const Controls& controls,
                                       std::span<const double> discrete) {
  // The components read the surfaces where the flight controls have put them (the pilot's
  // inputs through the gearing, or the actuators' positions among the discrete states).
  return vehicle_derivative_in(vehicle, mass, env, s, flight_conditions(s, env, vehicle.surface_positions(controls, discrete)),
                               discrete);
}

RigidBodyDerivative vehicle_derivative_in(const Vehicle& vehicle, const MassProperties& mass, const Environment& env,
                                          const RigidBodyState& s, const FlightConditions& c,
                                          std::span<const double> discrete) {
  if (vehicle.continuous_state_count() == 0 && vehicle.discrete_state_count() == 0)  // no component state
    return rigid_body_derivative(s, c.T_ecef_from_body, mass, vehicle.forces(c), env.earth);
  ComponentStates components_dot;
  const ForcesMoments f = vehicle.forces(c, s.components, discrete, components_dot);
  RigidBodyDerivative d = rigid_body_derivative(s, c.T_ecef_from_body, mass, f, env.earth);
  d.components_dot = components_dot;
  return d;
}

RigidBodyDerivative Simulation::derivative(const RigidBodyState& s, const Controls& controls) const {
  return vehicle_derivative(*vehicle_, mass_, env_, s, controls, discrete_);
}

RigidBodyDerivative Simulation::derivative(const RigidBodyState& s, const Controls& controls,
                                           const StepNeighbourhood& near) const {
  return vehicle_derivative_in(*vehicle_, mass_, env_, s,
                               flight_conditions(s, env_, vehicle_->surface_positions(controls, discrete_), near),
                               discrete_);
}

void Simulation::load_fuel() {
  fuel_kg_.clear();
  for (const auto& t : vehicle_->fuel_tanks()) fuel_kg_.push_back(t.initial_kg);
  mass_ = vehicle_->mass();
}

double Simulation::fuel_total_kg() const {
  double total = 0.0;
  for (double f : fuel_kg_) total += f;
  return total;
}

Controls Simulation::fed(const Controls& c) const {
  if (fuel_kg_.empty() || fuel_total_kg() > 0.0) return c;
  Controls starved = c;
  starved.mixture = 0.0;  // dry tanks: nothing reaches the cylinders, as at mixture cut-off
  return starved;
}

void Simulation::burn_fuel(const FlightConditions& c, double dt_s) {
  if (fuel_kg_.empty() || fuel_frozen_) return;
  double burn_kg = vehicle_->fuel_flow_kg_s(c, state_.components, discrete_) * dt_s;
  if (!(burn_kg > 0.0)) return;
  // Equal shares from the tanks that still hold fuel (the selector on BOTH); what an emptied
  // tank cannot give comes from the others on the next pass.
  for (int pass = 0; pass < static_cast<int>(fuel_kg_.size()) && burn_kg > 0.0; ++pass) {
    int feeding = 0;
    for (double f : fuel_kg_) feeding += f > 0.0 ? 1 : 0;
    if (feeding == 0) break;
    const double share = burn_kg / feeding;
    for (double& f : fuel_kg_) {
      if (!(f > 0.0)) continue;
      const double taken = std::min(f, share);
      f -= taken;
      burn_kg -= taken;
    }
  }
  mass_ = vehicle_->mass_with_fuel(fuel_kg_);
}

void Simulation::step(const Controls& pilot) {
  const double h = step_s_;
  controls_ = pilot;
  vehicle_->actuate(pilot, discrete_, h);  // the actuators move once per step, before RK4
  // The surfaces hold still during the step (the actuators moved above): their positions are a
  // per-step quantity, computed once here rather than in each of the four derivatives.
  const Controls surfaces = vehicle_->surface_positions(fed(pilot), discrete_);
  // The first stage's conditions are those the last step worked out at the state it ended at,
  // where they are kept: the same numbers, once they carry this step's surfaces.
  if (conditions_at_state_) conditions_at_state_->controls = surfaces;
  const FlightConditions& start =
      conditions_at_state_ ? *conditions_at_state_ : conditions_at_state_.emplace(flight_conditions(state_, env_, surfaces));
  // The later stages find their position and air from the start's (step_neighbourhood.h).
  const StepNeighbourhood near(start, env_);
  auto f = [&](const RigidBodyState& s) {
    return vehicle_derivative_in(*vehicle_, mass_, env_, s, flight_conditions(s, env_, surfaces, near), discrete_);
  };
  const RigidBodyDerivative k1 = vehicle_derivative_in(*vehicle_, mass_, env_, state_, start, discrete_);  // (2.33)
  const RigidBodyDerivative k2 = f(advance(state_, k1, 0.5 * h));  // (2.34)
  const RigidBodyDerivative k3 = f(advance(state_, k2, 0.5 * h));  // (2.35)
  const RigidBodyDerivative k4 = f(advance(state_, k3, h));        // (2.36)
  state_ = advance(state_, rk4_slope(k1, k2, k3, k4), h);       // (2.32)
  state_.att_ecef.normalize();  // keep the quaternion a rotation; the error is O(h^5) per step
  conditions_at_state_.reset();
  ++step_count_;
  // Stateful subsystems advance once per step, outside the derivative (and never inside RK4).
  if (discrete_.empty() && fuel_kg_.empty()) return;
  // Once, for both, with the surfaces as the derivatives saw them.
  const FlightConditions& after = conditions_at_state_.emplace(flight_conditions(state_, env_, surfaces));
  if (!discrete_.empty()) vehicle_->update(after, state_.components, discrete_, h);
  burn_fuel(after, h);
}

}  // namespace fdm
