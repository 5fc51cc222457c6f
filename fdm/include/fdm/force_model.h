#pragma once
// A physical component that produces forces and moments (a body, a wing, a gear leg, an engine).
//
// A component may keep state of its own, of two kinds:
//  - continuous states, integrated by RK4 together with the rigid body (an engine's shaft speed,
//    a rotor's speed): the component gives their time derivatives from compute_with_state();
//  - discrete states, advanced once per step after RK4 by update() (an engine running or not,
//    the anchor of a tyre's static friction).
// Both live in the Simulation, not in the component: vehicles are immutable and may be shared by
// several simulations. compute() and compute_with_state() are const and have no side effects:
// RK4 calls them four times per step.
#include <cstddef>
#include <optional>
#include <span>

#include "fdm/flight_conditions.h"
#include "fdm/rigid_body.h"

namespace fdm {

/// What components show on the panel, summed over the vehicle's components (engine speed of the
/// first engine that reports one). Zero where a vehicle has no such component.
struct ComponentReadings {
  double engine_rpm = 0.0;
  double engine_power_W = 0.0;        // net shaft power
  double manifold_pressure_Pa = 0.0;
  double fuel_flow_kg_s = 0.0;
  double rotor_rpm = 0.0;
  double main_rotor_power_W = 0.0;    // aerodynamic (shaft) power of the main rotor(s)
  double tail_rotor_power_W = 0.0;
  double main_rotor_thrust_N = 0.0;
  double collective_pitch_rad = 0.0;  // main rotor blade pitch at 75 % radius
  bool low_rotor_rpm = false;         // below the rotor's low-rpm warning speed
  int engines_running = 0;
  int wheels_on_ground = 0;           // landing-gear legs in contact
  /// The landing-gear leg furthest beyond its stroke (a bottomed strut, LandingGearParams::stroke_m):
  /// its compression and its stroke [m]; both 0 when no strut is bottomed.
  double bottomed_compression_m = 0.0;
  double bottomed_stroke_m = 0.0;
};

/// The control surfaces' deflections [rad], positive trailing edge down (elevator, ailerons,
/// flaps, trim tab) or left (rudder), for people: the trim's report, the panel, the scene.
struct SurfaceDeflections {
  double elevator_rad = 0.0, pitch_trim_rad = 0.0, rudder_rad = 0.0, flap_rad = 0.0;
  double aileron_left_rad = 0.0, aileron_right_rad = 0.0;
  /// The ailerons' half difference: positive rolls to the right (left aileron down).
  double aileron_rad() const { return 0.5 * (aileron_left_rad - aileron_right_rad); }
};

class ForceModel {
 public:
  virtual ~ForceModel() = default;

  /// Forces and moments about the body origin, in body axes, of a component without state.
  virtual ForcesMoments compute(const FlightConditions&) const { return {}; }

  /// Sizes of the component's own states (none by default).
  virtual std::size_t continuous_state_count() const { return 0; }
  virtual std::size_t discrete_state_count() const { return 0; }
  /// Their values at the initial conditions.
  virtual void initialize(std::span<double> /*continuous*/, std::span<double> /*discrete*/) const {}
  /// Their values for a start in steady flight (engines running at a typical speed): the starting
  /// point of a trim, or a reposition in the air. By default the same as initialize().
  virtual void initialize_in_flight(std::span<double> continuous, std::span<double> discrete) const {
    initialize(continuous, discrete);
  }

  /// Forces and moments, given the component's states; writes the derivatives of its continuous
  /// states into `continuous_dot`. Pure. By default a stateless compute().
  virtual ForcesMoments compute_with_state(const FlightConditions& c, std::span<const double> /*continuous*/,
                                           std::span<const double> /*discrete*/,
                                           std::span<double> /*continuous_dot*/) const {
    return compute(c);
  }

  /// For a component that acts only where it touches the ground (a wheel, a skid): how far below
  /// the body origin it can reach in any attitude [m], its own margin included. While the origin
  /// is higher than that above the highest ground, such a component must give no force and no
  /// state derivative: Vehicle::forces does not ask it then. None for any other component.
  virtual std::optional<double> ground_reach_m() const { return std::nullopt; }

  /// Once per step, after RK4, at the new state: advances the discrete states (over `dt_s`).
  virtual void update(const FlightConditions& /*c*/, std::span<const double> /*continuous*/,
                      std::span<double> /*discrete*/, double /*dt_s*/) const {}
  /// The flap deflection at Controls::flaps = 1, for a component that has flaps (else 0).
  virtual double flap_travel_rad() const { return 0.0; }
  /// Writes the deflections of the control surfaces this component has at these positions.
  virtual void add_deflections(const Controls& /*positions*/, SurfaceDeflections& /*d*/) const {}
  /// For a piston engine: the mixture lever setting of its best power at this air density.
  virtual std::optional<double> best_power_mixture(double /*density_kg_m3*/) const { return std::nullopt; }
  /// The fuel the component burns at this state [kg/s] (an engine's): what read() adds to
  /// ComponentReadings::fuel_flow_kg_s, without the rest of the readings. 0 by default.
  virtual double fuel_flow_kg_s(const FlightConditions& /*c*/, std::span<const double> /*continuous*/,
                                std::span<const double> /*discrete*/) const {
    return 0.0;
  }
  /// Adds what the component shows on the panel at this state (engine speed, power, ...).
  virtual void read(const FlightConditions& /*c*/, std::span<const double> /*continuous*/,
                    std::span<const double> /*discrete*/, ComponentReadings& /*readings*/) const {}
};

}  // namespace fdm
