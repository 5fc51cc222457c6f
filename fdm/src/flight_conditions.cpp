#include "fdm/flight_conditions.h"

#include <algorithm>
#include <cmath>

namespace fdm {

namespace {

// Everything else follows from the position and the air.
FlightConditions conditions_at(const RigidBodyState& s, const Environment& env, const Controls& controls,
                               const GeodeticTrig& position, const AtmosphereState& air) {
  FlightConditions c;
  c.controls = controls;
  c.position = position;
  c.pos_ecef_m = s.pos_ecef_m;
  c.terrain = env.terrain.get();
  const Eigen::Matrix3d T_ned_from_ecef = Ellipsoid::dcm_ned_from_ecef(c.position);
  c.T_ecef_from_body = s.att_ecef.normalized().toRotationMatrix();
  c.T_body_from_ned = (T_ned_from_ecef * c.T_ecef_from_body).transpose();
  c.vel_body_mps = s.vel_body_mps;
  c.vel_ned_mps = c.T_body_from_ned.transpose() * s.vel_body_mps;
  c.wind_ned_mps = env.wind.wind_ned_mps(c.position.height_m);
  c.vel_air_body_mps = s.vel_body_mps - c.T_body_from_ned * c.wind_ned_mps;
  c.omega_air_body_rps = s.omega_body_rps - env.earth.omega_body_rps(c.T_ecef_from_body);
  c.omega_inertial_body_rps = s.omega_body_rps;
  c.air = air;
  c.tas_mps = c.vel_air_body_mps.norm();
  c.mach = c.tas_mps / c.air.speed_of_sound_mps;
  c.dynamic_pressure_Pa = 0.5 * c.air.density_kg_m3 * c.tas_mps * c.tas_mps;
  return c;
}

}  // namespace

FlightConditions flight_conditions(const RigidBodyState& s, const Environment& env, const Controls& controls) {
  const GeodeticTrig position = env.earth.ellipsoid.to_geodetic_trig(s.pos_ecef_m);
  return conditions_at(s, env, controls, position, env.atmosphere.at_geometric(position.height_m));
}

FlightConditions flight_conditions(const RigidBodyState& s, const Environment& env, const Controls& controls,
                                   const StepNeighbourhood& near) {
  const GeodeticTrig position = near.position_at(s.pos_ecef_m);
  return conditions_at(s, env, controls, position, near.air_at(position.height_m));
}

const FlightConditions::LatLon& FlightConditions::lat_lon() const {
  if (!lat_lon_) lat_lon_ = LatLon{std::atan2(position.sin_lat, position.cos_lat), std::atan2(position.sin_lon, position.cos_lon)};
  return *lat_lon_;
}

Geodetic geodetic_at_offset(const FlightConditions& c, const Eigen::Vector3d& offset_ned_m) {
  constexpr double kMeanRadius_m = 6371008.8;  // only to place a nearby point
  const double r = kMeanRadius_m + c.position.height_m;
  Geodetic g;
  g.latitude_rad = c.latitude_rad() + offset_ned_m.x() / r;
  g.longitude_rad = c.longitude_rad() + offset_ned_m.y() / (r * std::max(c.position.cos_lat, 1e-9));
  g.height_m = c.position.height_m - offset_ned_m.z();
  return g;
}

}  // namespace fdm
