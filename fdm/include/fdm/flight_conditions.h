#pragma once
// The quantities that force models need, derived once per derivative evaluation from the state,
// the pilot's inputs and the environment: position, attitude, air data.
#include <Eigen/Core>

#include "fdm/atmosphere.h"
#include "fdm/controls.h"
#include "fdm/environment.h"
#include "fdm/geodesy.h"
#include "fdm/rigid_body.h"
#include "fdm/rotations.h"

namespace fdm {

struct FlightConditions {
  Controls controls;                      // the pilot's inputs of this step
  Geodetic position;
  Eigen::Matrix3d T_body_from_ned;
  Eigen::Vector3d vel_ned_mps;            // relative to the Earth
  Eigen::Vector3d wind_ned_mps;
  Eigen::Vector3d vel_air_body_mps;       // relative to the air mass
  Eigen::Vector3d omega_air_body_rps;     // body rate relative to the (Earth-fixed) air mass
  Eigen::Vector3d omega_inertial_body_rps;  // body rate relative to inertial space
  AtmosphereState air;
  double tas_mps = 0.0;
  AeroAngles angles;
  double mach = 0.0;
  double dynamic_pressure_Pa = 0.0;
};

FlightConditions flight_conditions(const RigidBodyState& s, const Environment& env, const Controls& controls = {});

}  // namespace fdm
