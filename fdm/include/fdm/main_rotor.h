#pragma once
// A helicopter's main rotor (spec 2.5.4): the frames of rotor_frames.h, the inflow of
// induced_velocity.h and the blade element and flapping of blade_element.h, put together for one
// rotor at a given rotor speed. Stateless: the rotor speed is the drive's state (rotor_system.h).
//
// The thrust acts along the tip-path plane's normal (the disc axes), not along the control axis as
// the spec assumes: with a teetering rotor (no hinge offset) the tilt of the thrust with the disc is
// the only way the rotor makes a moment about the hub, so without it cyclic would not control
// attitude. The profile drag's in-plane H force acts aft in control-wind axes. The blades' flapping
// is quasi-steady (the spec's first-harmonic solution at every instant). Near the ground the inflow
// is slowed by Cheeseman and Bennett's factor (blade_element.h).
#include <Eigen/Core>

#include "fdm/blade_element.h"
#include "fdm/controls.h"
#include "fdm/flight_conditions.h"
#include "fdm/rigid_body.h"
#include "fdm/rotor_frames.h"

namespace fdm {

struct MainRotorParameters {
  Eigen::Vector3d hub_body_m = Eigen::Vector3d::Zero();
  double shaft_tilt_rad = 0.0;       // forward positive
  rotor::Rotation rotation = rotor::Rotation::CounterClockwise;
  rotor::RotorBlades blades;
  double blade_flap_inertia_kgm2 = 0.0;   // J_B about the flapping (teeter) hinge, per blade
  double blade_first_moment_kgm = 0.0;    // S_B, per blade
  // Blade pitch at 75 % radius at collective 0 and 1; swashplate tilts at full cyclic.
  double collective_min_rad = 0.0, collective_max_rad = 0.0;
  double cyclic_forward_rad = 0.0, cyclic_aft_rad = 0.0;   // Controls::pitch -1 and +1
  double cyclic_left_rad = 0.0, cyclic_right_rad = 0.0;    // Controls::roll -1 and +1
};

struct MainRotorOutput {
  ForcesMoments loads;            // aerodynamic force at the hub and its moment about the body origin
  double torque_Nm = 0.0;         // aerodynamic torque about the shaft, resisting rotation when positive
  double power_W = 0.0;           // torque * Omega
  double thrust_N = 0.0;
  double thrust_coefficient = 0.0;
  double lambda_0 = 0.0, lambda_1c = 0.0, mu = 0.0, mu_z = 0.0;
  rotor::Flapping flapping;
  Eigen::Vector3d spin_axis_body = Eigen::Vector3d::Zero();  // unit, along the rotor's angular velocity
};

class MainRotor {
 public:
  explicit MainRotor(const MainRotorParameters& p);  // throws std::invalid_argument

  const MainRotorParameters& parameters() const { return p_; }
  double disc_area_m2() const { return area_; }
  /// The rotor at speed omega (rad/s) in the flight conditions (controls included).
  MainRotorOutput evaluate(const FlightConditions& c, double omega_rad_s) const;

  /// evaluate() in its three parts, for a caller that solves two rotors' inflows together
  /// (RotorSystem, rotor::solve_thrust_and_inflow of two): the problem the thrust and inflow
  /// solution is given, then the loads from its out-of-ground-effect result. evaluate() is
  /// output(c, omega, x, solve_thrust_and_inflow(x.blade, x.in)) for x = solution_inputs(c, omega).
  struct Solution {
    bool loaded = false;             // false: the rotor is stopped (below 1 rad/s); nothing to solve
    Eigen::Matrix3d wind_from_body;  // control-wind axes from body axes
    rotor::BladeParameters blade;    // with the Lock number at this air density
    rotor::BladeInputs in;           // lambda_0 and lambda_1c still to be found
  };
  Solution solution_inputs(const FlightConditions& c, double omega_rad_s) const;
  /// The swashplate's tilts back and right for these controls, and their sines and cosines: a
  /// per-step quantity (the controls hold still through a step).
  struct Swashplate {
    double back_rad = 0.0, right_rad = 0.0;
    rotor::TiltTrig trig;
  };
  void tilts(const Controls& c, double& back_rad, double& right_rad) const;
  Swashplate swashplate(const Controls& c) const;
  /// The same with the swashplate given: `s` must be swashplate(c.controls) (kept for the step).
  Solution solution_inputs(const FlightConditions& c, double omega_rad_s, const Swashplate& s) const;
  MainRotorOutput output(const FlightConditions& c, double omega_rad_s, const Solution& x,
                         rotor::ThrustInflow free_air) const;
  /// What a stopped rotor gives: no load (the spin axis alone).
  MainRotorOutput unloaded() const;
  /// Blade pitch at the root for Controls::collective (0..1).
  double root_pitch_rad(double collective) const;
  /// The hub's height above the terrain below it (infinite without terrain): the ground effect's z.
  double hub_height_m(const FlightConditions& c) const;
  /// Whether the hub may be within the ground effect's reach of the terrain (its highest point).
  bool within_ground_effect_reach(const FlightConditions& c) const;

 private:
  MainRotorParameters p_;
  double area_ = 0.0;
  rotor::BladeParameters blade_;   // the Lock number set per evaluation, with the air density
  double lock_per_density_ = 0.0;  // a c R^4 / J_B
  Eigen::Matrix3d rotor_from_body_;
  Eigen::Vector3d spin_axis_body_;  // unit, along the rotor's angular velocity
};

}  // namespace fdm
