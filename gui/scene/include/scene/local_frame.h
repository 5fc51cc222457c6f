#pragma once
// The scene's coordinates: east-north-up [m] at the airfield reference point, in double
// precision. Vertices are floats relative to it (1 mm resolution 16 km out); camera and model
// matrices are computed here in double precision, so nothing swims far from the origin.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <osg/Matrixd>
#include <osg/Vec3d>

#include "fdm/geodesy.h"
#include "fdm/rt/snapshot.h"

namespace flightsim::scene {

/// Where the vehicle is and how it is turned, in the local frame.
struct Pose {
  osg::Vec3d position;          // of the body origin (the reference CG)
  Eigen::Matrix3d enu_from_body;  // columns: body x (forward), y (right), z (down) in ENU
  /// The vehicle's own level frame: columns its local east, north and up (the ellipsoid normal
  /// under it) in the scene's ENU. The airfield's up is not the vehicle's far from the field (48 deg
  /// apart over lat 0, lon 0): horizons, the chase camera and the sky take this one.
  Eigen::Matrix3d enu_from_level = Eigen::Matrix3d::Identity();
  fdm::Geodetic geodetic;  // where the body origin is (the sun's position is worked out for it)
};

class LocalFrame {
 public:
  explicit LocalFrame(const fdm::Geodetic& origin);

  osg::Vec3d from_ecef(const Eigen::Vector3d& r_ecef_m) const;
  Eigen::Vector3d to_ecef(const osg::Vec3d& p) const;
  osg::Vec3d from_geodetic(const fdm::Geodetic& g) const { return from_ecef(ellipsoid_.to_ecef(g)); }
  fdm::Geodetic to_geodetic(const osg::Vec3d& p) const { return ellipsoid_.to_geodetic(to_ecef(p)); }
  /// The local level frame (east, north, up: the ellipsoid normal) at a point of the scene, as
  /// columns in the scene's ENU.
  Eigen::Matrix3d enu_from_level_at(const osg::Vec3d& p) const { return enu_from_level_at(to_geodetic(p)); }
  Eigen::Matrix3d enu_from_level_at(const fdm::Geodetic& g) const;
  /// The local up (the ellipsoid normal) at a point of the scene.
  osg::Vec3d up_at(const osg::Vec3d& p) const;

  Pose pose(const fdm::rt::Snapshot& s) const;
  /// Body-to-local placement of a model built in body axes, as an OSG (row-vector) matrix.
  static osg::Matrixd model_matrix(const Pose& pose);
  /// OSG matrix of a rotation (column-vector convention in Eigen) plus a translation.
  static osg::Matrixd to_osg(const Eigen::Matrix3d& rotation, const osg::Vec3d& translation);

 private:
  fdm::Ellipsoid ellipsoid_;
  Eigen::Vector3d origin_ecef_;
  Eigen::Matrix3d enu_from_ecef_;
};

}  // namespace flightsim::scene
