#include "fdm/ground_plane.h"

#include <cmath>
#include <optional>

#include <Eigen/Geometry>

#include "fdm/geodesy.h"

namespace fdm {

namespace {

enum Slot : std::size_t { kPointX, kPointY, kPointZ, kNormalX, kNormalY, kNormalZ, kSurfaceTag };
static_assert(kSurfaceTag == kGroundPlaneSize - 1, "ground_plane_kept reads the tag last");

// 0: no plane kept; else 1 + 2 x surface + wet.
double surface_tag(Surface s, bool wet) { return 1.0 + 2.0 * static_cast<double>(s) + (wet ? 1.0 : 0.0); }

}  // namespace

LocalGround ask_ground_under(const FlightConditions& c, const Eigen::Vector3d& offset_ned_m) {
  const TerrainSample ts = c.terrain->at(geodetic_at_offset(c, offset_ned_m));
  LocalGround g;
  const double nn = ts.normal_ned.norm();
  if (nn > 0.0 && std::isfinite(nn)) g.normal_ned = ts.normal_ned / nn;
  // The point of the ground straight below (the ellipsoid taken flat under the vehicle).
  g.point_ned_m = Eigen::Vector3d(offset_ned_m.x(), offset_ned_m.y(), c.position.height_m - ts.elevation_m);
  g.surface = ts.surface;
  g.wet = ts.wet;
  return g;
}

void keep_ground_plane(const FlightConditions& c, const Eigen::Vector3d& offset_ned_m, std::span<double> kept) {
  const LocalGround g = ask_ground_under(c, offset_ned_m);
  const Eigen::Matrix3d T_ecef_from_ned = Ellipsoid::dcm_ned_from_ecef(c.position).transpose();
  const Eigen::Vector3d point_ecef = c.pos_ecef_m + T_ecef_from_ned * g.point_ned_m;
  const Eigen::Vector3d normal_ecef = T_ecef_from_ned * g.normal_ned;
  for (int i = 0; i < 3; ++i) {
    kept[kPointX + i] = point_ecef[i];
    kept[kNormalX + i] = normal_ecef[i];
  }
  kept[kSurfaceTag] = surface_tag(g.surface, g.wet);
}

namespace {

struct Plane {
  Eigen::Vector3d point_m, normal;  // in the frame of the rotation given, from the body origin
  Surface surface;
  bool wet;
};

// The kept plane turned into a frame by T_frame_from_ecef, if one is kept and the point
// `offset_m` (in that frame) is within its reach; else none (the caller asks the terrain).
template <class Rotation>
std::optional<Plane> kept_plane(const FlightConditions& c, const Rotation& T_frame_from_ecef,
                                const Eigen::Vector3d& offset_m, std::span<const double> kept) {
  // No plane, or a tag no surface has (a moment restored from a damaged file): ask.
  constexpr double kLastTag = 2.0 * static_cast<double>(Surface::Water) + 2.0;
  if (!ground_plane_kept(kept) || !(kept[kSurfaceTag] <= kLastTag)) return std::nullopt;
  Plane p;
  // The difference first: both are ~6.4e6 m, and their difference is exact to a nanometre.
  p.point_m = T_frame_from_ecef * (Eigen::Vector3d(kept[kPointX], kept[kPointY], kept[kPointZ]) - c.pos_ecef_m);
  p.normal = T_frame_from_ecef * Eigen::Vector3d(kept[kNormalX], kept[kNormalY], kept[kNormalZ]);
  // Out of reach along the ground (a state set elsewhere): ask.
  const Eigen::Vector3d r = offset_m - p.point_m;
  const double along_normal = p.normal.dot(r);
  if (r.squaredNorm() - along_normal * along_normal > kGroundPlaneReach_m * kGroundPlaneReach_m) return std::nullopt;
  const auto tag = static_cast<int>(kept[kSurfaceTag]) - 1;
  p.surface = static_cast<Surface>(tag / 2);
  p.wet = tag % 2 == 1;
  return p;
}

}  // namespace

LocalGround ground_under(const FlightConditions& c, const Eigen::Vector3d& offset_ned_m, std::span<const double> kept) {
  const std::optional<Plane> p = kept_plane(c, Ellipsoid::dcm_ned_from_ecef(c.position), offset_ned_m, kept);
  if (!p) return ask_ground_under(c, offset_ned_m);
  return {p->point_m, p->normal, p->surface, p->wet};
}

BodyGround ground_under_body(const FlightConditions& c, const Eigen::Vector3d& offset_body_m,
                             std::span<const double> kept) {
  if (const std::optional<Plane> p = kept_plane(c, c.T_ecef_from_body.transpose(), offset_body_m, kept))
    return {p->point_m, p->normal, p->surface, p->wet};
  // None kept (the first step, a reset, a test): the terrain asked now, turned into body axes.
  const LocalGround g = ask_ground_under(c, c.T_body_from_ned.transpose() * offset_body_m);
  return {c.T_body_from_ned * g.point_ned_m, c.T_body_from_ned * g.normal_ned, g.surface, g.wet};
}

}  // namespace fdm
