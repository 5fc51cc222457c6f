#pragma once
// The terrain's plane under a point of the vehicle (a wheel, a wing's aerodynamic centre), taken
// once per step and read by the step's four derivative evaluations (docs/performance.md, "The
// ground once per step").
//
// A component that touches the ground keeps kGroundPlaneSize doubles among its discrete states:
// a point of the plane and its unit normal, both in ECEF, and the surface. update() takes them at
// the state a step ends at (the next step's start, where the stateful subsystems advance), and
// ground_under() places that plane in the body origin's NED frame at each evaluation: a rotation
// and two dot products, no geodetic conversion and no heightfield search.
//
// The error against asking the terrain at each evaluation. A heightfield is made of triangles,
// each a plane (heightfield_terrain.h), so while the point stays in the triangle it was taken in
// the kept plane is the terrain itself: the two differ only by rounding and by the ellipsoid's
// sag over the step's travel d (d^2 / 2R: 2e-8 m for d = 0.5 m), FlatTerrain's curvature
// included. Where the point crosses an edge within the step, the height under it differs by at
// most |g1 - g2| d, the change of the gradient across the edge times the travel d = v h (a wheel
// rolling at 30 m/s in a 5 ms step: 0.15 m), and the normal by the angle between the triangles;
// the next step takes the new triangle's plane. The derivative stays a pure function of the
// state, the inputs, the environment and the discrete states, so runs repeat bit for bit.
//
// Beyond kGroundPlaneReach_m from where it was taken (a state set elsewhere, a rewind), or before
// any was taken (the first step, a reset), the terrain is asked as before.
#include <cstddef>
#include <span>

#include <Eigen/Core>

#include "fdm/flight_conditions.h"
#include "fdm/terrain.h"

namespace fdm {

/// The ground near a point, in the body origin's NED frame.
struct LocalGround {
  Eigen::Vector3d point_ned_m = Eigen::Vector3d::Zero();  // a point of the plane, from the body origin
  Eigen::Vector3d normal_ned = Eigen::Vector3d(0, 0, -1);  // unit, up out of the ground
  Surface surface = Surface::Concrete;
  bool wet = false;
  /// Distance of a point (from the body origin, NED) above the plane, along the normal.
  double height_along_normal_m(const Eigen::Vector3d& r_ned_m) const { return normal_ned.dot(r_ned_m - point_ned_m); }
};

/// The same ground in body axes: its point from the body origin and its normal both in body axes,
/// for the landing gear, whose strut, wheel and velocities live there (landing_gear.h).
struct BodyGround {
  Eigen::Vector3d point_body_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_body = Eigen::Vector3d(0, 0, -1);  // unit, up out of the ground
  Surface surface = Surface::Concrete;
  bool wet = false;
  double height_along_normal_m(const Eigen::Vector3d& r_body_m) const { return normal_body.dot(r_body_m - point_body_m); }
};

/// Doubles a kept plane takes among a component's discrete states: point (3), normal (3), surface.
inline constexpr std::size_t kGroundPlaneSize = 7;
/// A kept plane serves points within this distance (along the ground) of where it was taken:
/// a point travels v h in a step, 2 m up to 400 m/s at the 5 ms step.
inline constexpr double kGroundPlaneReach_m = 2.0;

/// The terrain under the point `offset_ned_m` from the body origin, asked now. c.terrain must be set.
LocalGround ask_ground_under(const FlightConditions& c, const Eigen::Vector3d& offset_ned_m);
/// Takes the plane under the point into `kept` (kGroundPlaneSize doubles).
void keep_ground_plane(const FlightConditions& c, const Eigen::Vector3d& offset_ned_m, std::span<double> kept);
/// Whether `kept` holds a plane (none before the first update, in the air, after a reset).
inline bool ground_plane_kept(std::span<const double> kept) {
  return kept.size() == kGroundPlaneSize && kept[kGroundPlaneSize - 1] >= 1.0;  // the surface's tag
}
/// The ground under the point: the kept plane when one is kept within reach, else asked now.
LocalGround ground_under(const FlightConditions& c, const Eigen::Vector3d& offset_ned_m, std::span<const double> kept);
/// The same for a point `offset_body_m` in body axes, the plane given in body axes: the kept one
/// turned by the attitude's rotation alone (T_ecef_from_body's transpose), without the NED frame's.
BodyGround ground_under_body(const FlightConditions& c, const Eigen::Vector3d& offset_body_m, std::span<const double> kept);

}  // namespace fdm
