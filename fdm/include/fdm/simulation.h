#pragma once
// One FDM instance: a vehicle in an environment, advanced by fixed-step RK4 (spec 2.3).
// No globals: any number of instances may run in one process.
#include <cstdint>
#include <memory>
#include <optional>
#include <span>

#include "fdm/controls.h"
#include "fdm/environment.h"
#include "fdm/flight_conditions.h"
#include "fdm/rigid_body.h"
#include "fdm/rotations.h"
#include "fdm/vehicle.h"

namespace fdm {

struct InitialConditions {
  Geodetic position;
  /// Either the velocity relative to the Earth in NED axes, or the true airspeed with angle of
  /// attack and sideslip (the velocity then follows from the attitude and the wind).
  Eigen::Vector3d vel_ned_mps = Eigen::Vector3d::Zero();
  std::optional<double> airspeed_mps;
  AeroAngles airspeed_angles;
  EulerAngles attitude;                                      // relative to local NED
  Eigen::Vector3d omega_body_rps = Eigen::Vector3d::Zero();  // relative to inertial space
  /// The components start as in steady flight (engines running: ForceModel::initialize_in_flight)
  /// rather than at rest; a trimmed start also gives their continuous states (shaft speeds).
  bool in_flight = false;
  ComponentStates component_states;  // empty: the vehicle's own start values
};

/// The rigid-body state that the initial conditions describe (without the component states).
RigidBodyState initial_state(const InitialConditions& ic, const Environment& env);

/// The derivative of the state of a vehicle whose components are in the discrete states
/// `discrete`: a pure function of its arguments (what RK4 evaluates four times per step).
RigidBodyDerivative vehicle_derivative(const Vehicle& vehicle, const Environment& env, const RigidBodyState& s,
                                       const Controls& controls, std::span<const double> discrete);
/// The same with other mass properties than the vehicle's initial ones (fuel burnt).
RigidBodyDerivative vehicle_derivative(const Vehicle& vehicle, const MassProperties& mass, const Environment& env,
                                       const RigidBodyState& s, const Controls& controls,
                                       std::span<const double> discrete);
/// The same with the flight conditions already worked out: `c` must be
/// flight_conditions(s, env, surfaces) with the surfaces' positions (Vehicle::surface_positions of
/// the inputs and the discrete states, which hold for a step), or its form near a step's start.
/// The conditions at the state a step ended at are its next step's first-stage conditions, once
/// their surfaces are that step's.
RigidBodyDerivative vehicle_derivative_in(const Vehicle& vehicle, const MassProperties& mass, const Environment& env,
                                          const RigidBodyState& s, const FlightConditions& c,
                                          std::span<const double> discrete);

class Simulation {
 public:
  Simulation(std::shared_ptr<const Vehicle> vehicle, Environment env, InitialConditions ic, double step_s);

  /// One RK4 step (2.32)-(2.36) of step_s seconds with the pilot's inputs held for the step; the
  /// stages after the first find their position and air near the step's start (step_neighbourhood.h).
  void step(const Controls& controls = {});
  /// Back to the initial conditions at time zero.
  void reset();
  /// Replaces the state; time goes on.
  void set_state(const RigidBodyState& s) {
    state_ = s;
    conditions_at_state_.reset();
  }
  /// Puts back an earlier state and its step count (to keep the last good state after a fault).
  /// The discrete states are those of the step that failed: they change only after a good step.
  void rewind_to(const RigidBodyState& s, std::uint64_t step_count) {
    state_ = s;
    step_count_ = step_count;
    conditions_at_state_.reset();
  }
  /// Puts the simulation at a moment taken earlier (fdm/rt/moment.h): the state with its
  /// component states, the step count, the components' discrete states, the fuel in each tank
  /// (the mass properties follow) and the inputs of the last step. The initial conditions stay.
  /// Throws std::invalid_argument if the sizes are not the vehicle's. Allocates nothing.
  void restore(const RigidBodyState& s, std::uint64_t step_count, std::span<const double> discrete,
               std::span<const double> fuel_kg, const Controls& last_controls);
  /// New initial conditions (a reposition): the state starts there, and reset() returns there.
  void reposition(const InitialConditions& ic);
  /// Another vehicle in the same place and motion (the mass properties change, the state stays).
  void change_vehicle(std::shared_ptr<const Vehicle> vehicle);
  const InitialConditions& initial_conditions() const { return ic_; }

  /// The derivative of the state: a pure function of (state, inputs, vehicle, environment).
  RigidBodyDerivative derivative(const RigidBodyState& s, const Controls& controls = {}) const;
  /// The same as a step's later stages work it out, near the step's start (step_neighbourhood.h).
  RigidBodyDerivative derivative(const RigidBodyState& s, const Controls& controls, const StepNeighbourhood& near) const;

  double step_s() const { return step_s_; }
  std::uint64_t step_count() const { return step_count_; }
  double time_s() const { return static_cast<double>(step_count_) * step_s_; }
  const RigidBodyState& state() const { return state_; }
  /// The components' discrete states (engine running, friction anchors, ...).
  const std::vector<double>& discrete_states() const { return discrete_; }
  const Controls& controls() const { return controls_; }  // the inputs of the last step
  /// Fuel in each of the vehicle's tanks; it burns once per step (after RK4) at the engines' fuel
  /// flow, drawn equally from the tanks that are not empty, and the mass properties follow.
  const std::vector<double>& fuel_kg() const { return fuel_kg_; }
  double fuel_total_kg() const;
  /// The mass properties of this instant (the vehicle's, with the fuel now in the tanks).
  const MassProperties& mass() const { return mass_; }
  /// Fuel freeze: the tanks keep their contents (a long test at constant weight).
  void set_fuel_frozen(bool frozen) { fuel_frozen_ = frozen; }
  bool fuel_frozen() const { return fuel_frozen_; }
  /// The control surfaces' positions now (the Controls the components read): the last step's
  /// inputs through the flight controls, with the actuators where they are.
  Controls surfaces() const { return vehicle_->surface_positions(controls_, discrete_); }
  FlightConditions conditions() const { return flight_conditions(state_, env_, surfaces()); }
  /// The same with other inputs (a trimmed state before its first step, say).
  FlightConditions conditions(const Controls& controls) const {
    return flight_conditions(state_, env_, vehicle_->surface_positions(controls, discrete_));
  }
  const Environment& environment() const { return env_; }
  const Vehicle& vehicle() const { return *vehicle_; }

 private:
  std::shared_ptr<const Vehicle> vehicle_;
  Environment env_;
  InitialConditions ic_;
  double step_s_;
  std::uint64_t step_count_ = 0;
  RigidBodyState state_;
  std::vector<double> discrete_;  // the components' discrete states (sized once per vehicle)
  Controls controls_;
  std::vector<double> fuel_kg_;   // per tank (sized once per vehicle)
  MassProperties mass_;
  bool fuel_frozen_ = false;
  // The flight conditions at state_, worked out after the last step (for the discrete states and
  // the fuel burn) and kept for the next step's first stage; empty when state_ has changed since.
  std::optional<FlightConditions> conditions_at_state_;
  void burn_fuel(const FlightConditions& after_step, double dt_s);
  void load_fuel();  // the vehicle's initial loading
  Controls fed(const Controls& c) const;  // with no fuel left, the mixture is cut off
};

}  // namespace fdm
