#pragma once
// A tail rotor by momentum and blade element theory (the main rotor's closed forms without
// flapping, spec 2.5.4): thrust along its axis, turned by the gear ratio from the main rotor, its
// collective pitch from the pedals. Stateless.
#include <Eigen/Core>

#include "fdm/blade_element.h"
#include "fdm/flight_conditions.h"
#include "fdm/rigid_body.h"

namespace fdm {

struct TailRotorParameters {
  Eigen::Vector3d hub_body_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d thrust_axis_body = Eigen::Vector3d::UnitY();  // unit, the direction of positive thrust
  rotor::RotorBlades blades;
  double gear_ratio = 1.0;              // tail rotor speed / main rotor speed
  // Blade pitch at 75 % radius at full left pedal (Controls::yaw = -1) and full right (+1).
  double pitch_left_rad = 0.0, pitch_right_rad = 0.0;
};

struct TailRotorOutput {
  ForcesMoments loads;
  double torque_Nm = 0.0;  // about its own shaft
  double power_W = 0.0;
  double thrust_N = 0.0;
  double lambda_0 = 0.0;
};

class TailRotor {
 public:
  explicit TailRotor(const TailRotorParameters& p);  // throws std::invalid_argument
  const TailRotorParameters& parameters() const { return p_; }
  /// At main rotor speed omega (rad/s).
  TailRotorOutput evaluate(const FlightConditions& c, double main_rotor_omega_rad_s) const;
  /// evaluate() in its parts, as MainRotor's: output(c, x, solve_thrust_and_inflow(blade(), x.in))
  /// for x = solution_inputs(c, omega).
  struct Solution {
    bool loaded = false;       // false: stopped (below 1 rad/s), no load
    double omega_rad_s = 0.0;  // its own speed
    Eigen::Vector3d edgewise = Eigen::Vector3d::Zero();  // the hub velocity in the disc plane, body axes
    double edge_mps = 0.0;     // its magnitude
    rotor::BladeInputs in;     // lambda_0 still to be found
  };
  Solution solution_inputs(const FlightConditions& c, double main_rotor_omega_rad_s) const;
  TailRotorOutput output(const FlightConditions& c, const Solution& x, rotor::ThrustInflow ti) const;
  const rotor::BladeParameters& blade() const { return blade_; }
  double root_pitch_rad(double pedal) const;

 private:
  TailRotorParameters p_;
  rotor::BladeParameters blade_;
  double area_ = 0.0;  // the disc's
};

}  // namespace fdm
