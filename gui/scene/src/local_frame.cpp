#include "scene/local_frame.h"

namespace flightsim::scene {

namespace {

// East-north-up from ECEF at a latitude and longitude: the NED rows reordered (spec section 2).
Eigen::Matrix3d enu_from_ecef_at(const fdm::Geodetic& g) {
  const Eigen::Matrix3d ned = fdm::Ellipsoid::dcm_ned_from_ecef(g.latitude_rad, g.longitude_rad);
  Eigen::Matrix3d enu;
  enu.row(0) = ned.row(1);
  enu.row(1) = ned.row(0);
  enu.row(2) = -ned.row(2);
  return enu;
}

}  // namespace

LocalFrame::LocalFrame(const fdm::Geodetic& origin)
    : ellipsoid_(fdm::Ellipsoid::wgs84()), origin_ecef_(ellipsoid_.to_ecef(origin)), enu_from_ecef_(enu_from_ecef_at(origin)) {}

osg::Vec3d LocalFrame::from_ecef(const Eigen::Vector3d& r) const {
  const Eigen::Vector3d p = enu_from_ecef_ * (r - origin_ecef_);
  return {p.x(), p.y(), p.z()};
}

Eigen::Vector3d LocalFrame::to_ecef(const osg::Vec3d& p) const {
  return origin_ecef_ + enu_from_ecef_.transpose() * Eigen::Vector3d(p.x(), p.y(), p.z());
}

Eigen::Matrix3d LocalFrame::enu_from_level_at(const fdm::Geodetic& g) const {
  return enu_from_ecef_ * enu_from_ecef_at(g).transpose();
}

osg::Vec3d LocalFrame::up_at(const osg::Vec3d& p) const {
  const Eigen::Vector3d up = enu_from_level_at(p).col(2);
  return {up.x(), up.y(), up.z()};
}

Pose LocalFrame::pose(const fdm::rt::Snapshot& s) const {
  const Eigen::Vector3d r(s.pos_ecef_m[0], s.pos_ecef_m[1], s.pos_ecef_m[2]);
  const Eigen::Quaterniond q(s.att_ecef_wxyz[0], s.att_ecef_wxyz[1], s.att_ecef_wxyz[2], s.att_ecef_wxyz[3]);
  const fdm::Geodetic g = ellipsoid_.to_geodetic(r);
  return {from_ecef(r), enu_from_ecef_ * q.normalized().toRotationMatrix(), enu_from_level_at(g), g};
}

osg::Matrixd LocalFrame::to_osg(const Eigen::Matrix3d& R, const osg::Vec3d& t) {
  // OSG multiplies row vectors from the left (v' = v M): M is R transposed, translation last row.
  return osg::Matrixd(R(0, 0), R(1, 0), R(2, 0), 0.0, R(0, 1), R(1, 1), R(2, 1), 0.0, R(0, 2), R(1, 2), R(2, 2), 0.0,
                      t.x(), t.y(), t.z(), 1.0);
}

osg::Matrixd LocalFrame::model_matrix(const Pose& pose) { return to_osg(pose.enu_from_body, pose.position); }

}  // namespace flightsim::scene
