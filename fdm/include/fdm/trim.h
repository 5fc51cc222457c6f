#pragma once
// Steady flight (trim): the state and controls at which the vehicle flies on without accelerating.
//
// Of airspeed, rate of climb and throttle, two are given and the third is solved for, together
// with the angles of attack and sideslip, pitch and roll attitude, the three flight controls and
// the components' continuous states (shaft speeds). All unknowns are solved at once, by
// Levenberg-Marquardt on the equations
//   u_dot = v_dot = w_dot = 0, p_dot = q_dot = r_dot = 0    body accelerations (2.25)
//   f_y = 0                                                 the ball centred (coordinated flight)
//   -v_down = climb                                         when the climb is given
//   x_component_dot = 0                                     steady shaft speeds
// with the body rates of a steady turn at the given rate of change of heading (Euler rates
// phi_dot = theta_dot = 0, psi_dot = R in (2.27) inverted) and the Earth's rotation. In straight
// flight f_y = 0 together with v_dot = 0 gives wings level. The unknowns are bounded (controls
// at their travel, throttle 0..1, alpha -20..30 deg); when no steady flight exists within the
// bounds, the result says which equation could not be met and which unknowns sat at a bound.
//
// A rotorcraft (a vehicle with a rotor: its components report a rotor speed) is trimmed on its
// own unknowns: pitch and roll attitude, collective, longitudinal and lateral cyclic, pedals and
// the components' states (rotor speed, clutch slip, governor), on the six body accelerations and
// the states' derivatives. The airspeed is given (0: hover); its horizontal part points along
// heading + track (0 forward, 90 deg right sideward, 180 deg rearward), and the climb is given
// or, with the throttle given (0: steady autorotation), solved for at the target's collective.
// Without a given throttle the twist grip is open (1) and the governor holds the rotor speed.
#include <optional>
#include <string>

#include "fdm/controls.h"
#include "fdm/environment.h"
#include "fdm/simulation.h"
#include "fdm/vehicle.h"

namespace fdm {

struct TrimTarget {
  Geodetic position;             // where; its height is the altitude
  double heading_rad = 0.0;
  // Exactly two of these three are given.
  std::optional<double> tas_mps;
  std::optional<double> climb_mps;  // relative to the Earth, up positive
  std::optional<double> throttle;   // 0..1
  double turn_rate_rps = 0.0;       // rate of change of heading, right positive
  /// Where the search for an unknown airspeed starts. Level flight at a given power has two
  /// solutions, the fast one and one behind the power curve; the solver finds the nearer.
  double tas_guess_mps = 60.0;
  Controls controls;                // the rest of the cockpit: flaps, mixture, magnetos, pitch trim
                                    // (a rotorcraft in autorotation: its collective)
  double track_rad = 0.0;           // rotorcraft: the horizontal velocity's direction from the heading
};

struct TrimResult {
  bool converged = false;
  std::string failure;          // why not: the unmet equation and the unknowns at their bounds
  InitialConditions initial;    // the trimmed state (component states included)
  Controls controls;            // the target's, with pitch, roll, yaw and throttle solved
  double tas_mps = 0.0, climb_mps = 0.0;
  AeroAngles angles;
  EulerAngles attitude;
  ComponentReadings readings;   // what the components show at the trimmed state (rotor power, ...)
  SurfaceDeflections deflections;  // the control surfaces, through the vehicle's flight controls
  double max_residual = 0.0;    // largest equation residual, m/s^2 or rad/s^2 (scaled, see trim.cpp)
  int iterations = 0;
};

/// True for a vehicle with a rotor: started in flight (engines running), its components report a
/// rotor speed. Trim solves such a vehicle as a rotorcraft; the window gives its keys to the
/// collective. Asked of the components, never of the name.
bool is_rotorcraft(const Vehicle& v, const Environment& env);

/// Solves for steady flight. Throws std::invalid_argument unless exactly two of airspeed, climb
/// and throttle are given.
TrimResult trim(const Vehicle& vehicle, const Environment& env, const TrimTarget& target);

}  // namespace fdm
