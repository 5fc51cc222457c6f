#pragma once
// The quantities that force models need, derived once per derivative evaluation from the state,
// the pilot's inputs and the environment: position, attitude, air data.
#include <optional>

#include <Eigen/Core>

#include "fdm/atmosphere.h"
#include "fdm/controls.h"
#include "fdm/environment.h"
#include "fdm/geodesy.h"
#include "fdm/rigid_body.h"
#include "fdm/rotations.h"
#include "fdm/step_neighbourhood.h"

namespace fdm {

struct FlightConditions {
  /// Angle of attack and sideslip of the whole body (components with their own local flow, like
  /// half-wings, compute their own). On demand: most force models never need them.
  AeroAngles angles() const { return aero_angles(vel_air_body_mps); }
  /// angles().alpha_rad alone (no sideslip's asin): the horizontal tail's downwash needs only it.
  double alpha_rad() const { return aero_alpha_rad(vel_air_body_mps); }

  Controls controls;                      // the pilot's inputs of this step
  GeodeticTrig position;                  // height and the trig of latitude and longitude
  Eigen::Vector3d pos_ecef_m = Eigen::Vector3d::Zero();  // of the body origin (the state's)
  /// The environment's ground, for the landing gear; not owned (the environment's shared_ptr
  /// keeps it alive); null: no ground.
  const Terrain* terrain = nullptr;
  /// Latitude and longitude as angles, for the terrain's queries: two atan2, made at the first
  /// query of the evaluation (in the air above the highest ground there is none).
  double latitude_rad() const { return lat_lon().latitude_rad; }
  double longitude_rad() const { return lat_lon().longitude_rad; }
  Eigen::Matrix3d T_ecef_from_body;       // of the normalized attitude quaternion
  Eigen::Matrix3d T_body_from_ned;
  Eigen::Vector3d vel_body_mps;           // relative to the Earth: the state's own
  Eigen::Vector3d vel_ned_mps;            // relative to the Earth
  Eigen::Vector3d wind_ned_mps;
  Eigen::Vector3d vel_air_body_mps;       // relative to the air mass
  Eigen::Vector3d omega_air_body_rps;     // body rate relative to the (Earth-fixed) air mass
  Eigen::Vector3d omega_inertial_body_rps;  // body rate relative to inertial space
  AtmosphereState air;
  double tas_mps = 0.0;
  double mach = 0.0;
  double dynamic_pressure_Pa = 0.0;

 private:
  struct LatLon {
    double latitude_rad, longitude_rad;
  };
  const LatLon& lat_lon() const;
  // Filled from `position` on first use. It depends on this evaluation's position only (each
  // evaluation builds its own FlightConditions), so the derivative stays a pure function.
  mutable std::optional<LatLon> lat_lon_;
};

FlightConditions flight_conditions(const RigidBodyState& s, const Environment& env, const Controls& controls = {});
/// The same at a state near a step's start, its position and air from `near` (step_neighbourhood.h).
FlightConditions flight_conditions(const RigidBodyState& s, const Environment& env, const Controls& controls,
                                   const StepNeighbourhood& near);

/// The geodetic position of a point `offset_ned_m` from the body origin (a wheel, a wing's
/// aerodynamic centre), for terrain queries: a local sphere of the mean radius. Against the
/// ellipsoid's meridian and prime-vertical radii that places the point up to 3e-3 of its
/// horizontal offset off (at 47 deg N: 0.2e-3 north, 2.9e-3 east), millimetres for the metres of a
/// gear's span; the ground's height under it is off by the slope times that (0.2 mm on 2 %).
Geodetic geodetic_at_offset(const FlightConditions& c, const Eigen::Vector3d& offset_ned_m);

}  // namespace fdm
