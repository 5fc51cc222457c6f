#include "scene/camera_rig.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace flightsim::scene {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Vector3d eig(const osg::Vec3d& v) { return {v.x(), v.y(), v.z()}; }
osg::Vec3d vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// A camera at `eye` looking at `target` with the horizon level: its right is horizontal for `up`.
CameraSetup look_at(const osg::Vec3d& eye, const osg::Vec3d& target, const Eigen::Vector3d& up, double vfov_deg,
                    double near_m) {
  const Eigen::Vector3d back = (eig(eye) - eig(target)).normalized();
  const Eigen::Vector3d right = up.cross(back).normalized();
  Eigen::Matrix3d cam;
  cam << right, back.cross(right), back;
  return {view_matrix(cam, eye), eye, vfov_deg, near_m, 40000.0};
}

// Unit horizontal direction of the nose, in the vehicle's own level frame (north when it points
// straight up or down).
Eigen::Vector3d heading_dir(const Pose& pose) {
  const Eigen::Vector3d up = pose.enu_from_level.col(2);
  const Eigen::Vector3d nose = pose.enu_from_body.col(0);
  const Eigen::Vector3d f = nose - up * up.dot(nose);
  return f.norm() > 1e-6 ? f.normalized() : Eigen::Vector3d(pose.enu_from_level.col(1));
}

}  // namespace

std::optional<View> view_from_name(const std::string& name) {
  if (name == "cockpit") return View::Cockpit;
  if (name == "chase") return View::Chase;
  if (name == "orbit") return View::Orbit;
  if (name == "tower") return View::Tower;
  return std::nullopt;
}

const char* view_name(View v) {
  switch (v) {
    case View::Cockpit: return "cockpit";
    case View::Chase: return "chase";
    case View::Orbit: return "orbit";
    case View::Tower: return "tower";
  }
  return "?";
}

osg::Matrixd view_matrix(const Eigen::Matrix3d& cam, const osg::Vec3d& eye) {
  return osg::Matrixd::inverse(LocalFrame::to_osg(cam, eye));
}

CameraSetup camera_for(View v, const Pose& pose, const ViewParameters& p) {
  const Eigen::Matrix3d& B = pose.enu_from_body;
  const osg::Vec3d target = pose.position;
  switch (v) {
    case View::Cockpit: {
      // Head rotation: yaw about body z (down), then pitch about the head's y (right).
      const CockpitVisual seat = p.seat.value_or(CockpitVisual{});
      const double pitch_deg = seat.head_pitch_deg + p.cockpit_pitch_deg;
      const Eigen::Matrix3d head = (Eigen::AngleAxisd(p.cockpit_yaw_deg * kDeg, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(pitch_deg * kDeg, Eigen::Vector3d::UnitY()))
                                       .toRotationMatrix();
      const Eigen::Matrix3d look = B * head;  // columns: forward, right, down
      Eigen::Matrix3d cam;
      cam << look.col(1), -look.col(2), -look.col(0);
      const osg::Vec3d eye = target + vec(B * eig(seat.eye_body_m));
      return {view_matrix(cam, eye), eye, 55.0, 0.2, 40000.0};
    }
    case View::Chase: {
      const Eigen::Vector3d f = heading_dir(pose), up = pose.enu_from_level.col(2);
      const osg::Vec3d eye = target + vec(-f * p.chase_distance_m + up * p.chase_height_m);
      return look_at(eye, target + vec(up * 0.8), up, 45.0, 1.0);
    }
    case View::Orbit: {
      const Eigen::Vector3d f = heading_dir(pose), up = pose.enu_from_level.col(2), r = f.cross(up);
      const double az = p.orbit_azimuth_deg * kDeg, el = p.orbit_elevation_deg * kDeg;
      const Eigen::Vector3d d = std::cos(el) * (std::cos(az) * f + std::sin(az) * r) + std::sin(el) * up;
      return look_at(target + vec(d) * p.orbit_distance_m, target, up, 45.0, 1.0);
    }
    case View::Tower: {
      // Zoom so that 40 m around the aircraft fill the height, within 2 .. 50 deg.
      const double dist = (target - p.tower_eye).length();
      const double fov = std::clamp(2.0 * std::atan(20.0 / std::max(dist, 1.0)) / kDeg, 2.0, 50.0);
      // The tower stands at the airfield: its vertical is the scene's.
      return look_at(p.tower_eye, target, Eigen::Vector3d::UnitZ(), fov, 2.0);
    }
  }
  return {};
}

void pan_head(ViewParameters& p, double yaw_deg, double pitch_deg) {
  p.cockpit_yaw_deg = std::clamp(p.cockpit_yaw_deg + yaw_deg, -kHeadYawLimitDeg, kHeadYawLimitDeg);
  p.cockpit_pitch_deg = std::clamp(p.cockpit_pitch_deg + pitch_deg, -kHeadPitchLimitDeg, kHeadPitchLimitDeg);
}

void hat_pan(ViewParameters& p, int x, int y, double dt_s) {
  const double step = kHatRateDegPerS * std::max(dt_s, 0.0);
  pan_head(p, std::clamp(x, -1, 1) * step, std::clamp(y, -1, 1) * step);
}

void centre_head(ViewParameters& p) { p.cockpit_yaw_deg = p.cockpit_pitch_deg = 0.0; }

}  // namespace flightsim::scene
