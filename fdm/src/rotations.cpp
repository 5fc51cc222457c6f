#include "fdm/rotations.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fdm {

Eigen::Matrix3d dcm_body_from_reference(const EulerAngles& e) {
  const double sf = std::sin(e.roll_rad), cf = std::cos(e.roll_rad);
  const double st = std::sin(e.pitch_rad), ct = std::cos(e.pitch_rad);
  const double sp = std::sin(e.heading_rad), cp = std::cos(e.heading_rad);
  Eigen::Matrix3d T;  // spec (1.4)
  T << ct * cp, ct * sp, -st,
       cp * sf * st - cf * sp, cf * cp + sf * st * sp, ct * sf,
       sf * sp + cf * cp * st, cf * st * sp - cp * sf, cf * ct;
  return T;
}

Eigen::Quaterniond quaternion_from_euler(const EulerAngles& e) {
  // Active z-y-x: first heading about the reference z, then pitch, then roll.
  return Eigen::Quaterniond(Eigen::AngleAxisd(e.heading_rad, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(e.pitch_rad, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(e.roll_rad, Eigen::Vector3d::UnitX()));
}

EulerAngles euler_from_dcm(const Eigen::Matrix3d& T) {
  EulerAngles e;
  const double horizontal = std::hypot(T(0, 0), T(0, 1));  // |cos(theta)|
  e.pitch_rad = std::atan2(-T(0, 2), horizontal);
  if (horizontal > 1e-9) {
    e.heading_rad = std::atan2(T(0, 1), T(0, 0));
    // Roll from the O(1) entries of rows 1 and 2 given heading, rather than atan2(T12, T22):
    // near +-90 deg T12 and T22 are O(cos theta), so rounding of ~1e-16 in them (a matrix from a
    // quaternion, say) would make roll and heading independently wrong by ~1e-16 / cos theta and
    // the rotation wrong by as much (1e-7 rad at the 1e-9 threshold). This way an error in
    // heading is carried into roll so that psi -/+ phi, which is what the matrix fixes there,
    // stays right. From (1.4): T20 sin psi - T21 cos psi = sin phi, T11 cos psi - T10 sin psi = cos phi.
    const double sp = std::sin(e.heading_rad), cp = std::cos(e.heading_rad);
    e.roll_rad = std::atan2(T(2, 0) * sp - T(2, 1) * cp, T(1, 1) * cp - T(1, 0) * sp);
  } else {
    // Gimbal lock: only psi - phi (theta = +90) or psi + phi (theta = -90) is defined.
    // With phi = 0, rows 1 of (1.4) reduce to [-sin psi, cos psi, 0] in both cases.
    e.roll_rad = 0.0;
    e.heading_rad = std::atan2(-T(1, 0), T(1, 1));
  }
  // atan2 gives -pi for a -0 sine; the documented range of heading is (-pi, pi].
  if (e.heading_rad <= -std::numbers::pi) e.heading_rad = std::numbers::pi;
  return e;
}

EulerAngles euler_from_quaternion(const Eigen::Quaterniond& q) {
  return euler_from_dcm(q.normalized().toRotationMatrix().transpose());
}

AeroAngles aero_angles(const Eigen::Vector3d& v) {
  AeroAngles a;
  const double speed = v.norm();
  if (speed <= 0.0) return a;
  a.alpha_rad = std::atan2(v.z(), v.x());
  a.beta_rad = std::asin(std::clamp(v.y() / speed, -1.0, 1.0));
  return a;
}

double aero_alpha_rad(const Eigen::Vector3d& v) { return v.norm() <= 0.0 ? 0.0 : std::atan2(v.z(), v.x()); }

Eigen::Matrix3d dcm_body_from_stability(double alpha) {
  const double sa = std::sin(alpha), ca = std::cos(alpha);
  Eigen::Matrix3d T;  // spec (2.45)
  T << -ca, 0.0, sa, 0.0, 1.0, 0.0, -sa, 0.0, -ca;
  return T;
}

Eigen::Matrix3d dcm_body_from_aero(double alpha, double beta) {
  const double sa = std::sin(alpha), ca = std::cos(alpha);
  const double sb = std::sin(beta), cb = std::cos(beta);
  Eigen::Matrix3d T;  // spec (2.47)
  T << -ca * cb, -ca * sb, sa, -sb, cb, 0.0, -sa * cb, -sa * sb, -ca;
  return T;
}

double wrap_pi(double a) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  a = std::fmod(a, two_pi);
  if (a <= -std::numbers::pi) a += two_pi;
  if (a > std::numbers::pi) a -= two_pi;
  return a;
}

}  // namespace fdm
