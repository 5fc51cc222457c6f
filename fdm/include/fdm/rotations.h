#pragma once
// Frames and rotations (spec 1.2-1.4.1, 2.45-2.49).
//
// All rotation matrices here are passive (spec 1.1): T_b_from_n maps the components of a
// vector in frame n to its components in frame b. Attitude quaternions follow Eigen's
// (Hamilton) convention and represent the active rotation that carries frame n onto frame b,
// so q.toRotationMatrix() is T_n_from_b = T_b_from_n^T. With that convention the spec's
// quaternion rate (2.28) is q_dot = 1/2 q (x) [0, omega_b].
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fdm {

/// Tait-Bryan z-y-x angles (spec 1.3): heading psi, then pitch theta, then roll phi. [rad]
struct EulerAngles {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double heading_rad = 0.0;
};

/// T(phi, theta, psi) of spec (1.4): components in the rotated (body) frame from the reference frame.
Eigen::Matrix3d dcm_body_from_reference(const EulerAngles& e);

/// Attitude quaternion (body relative to the reference frame) from Euler angles.
Eigen::Quaterniond quaternion_from_euler(const EulerAngles& e);

/// Euler angles from a passive matrix T_b_from_n. Pitch comes from atan2, so it is accurate near
/// +-90 deg; within 1e-9 rad of the singularity roll is set to zero and the whole rotation about
/// the vertical is given to heading. Heading is returned in (-pi, pi].
EulerAngles euler_from_dcm(const Eigen::Matrix3d& T_b_from_n);
EulerAngles euler_from_quaternion(const Eigen::Quaterniond& q_n_to_b);

/// Angle of attack and sideslip (spec 2.48, 2.49) from the air-relative velocity in body axes.
/// The spec writes alpha = atan(w / sqrt(u^2 + v^2)); with the aerodynamic frame of (2.47) the
/// freestream is V [cos a cos b, sin b, sin a cos b], which gives alpha = atan2(w, u) as in
/// Stevens & Lewis [9] eq. 2.3-6. We follow Stevens & Lewis. Both are zero at zero airspeed.
struct AeroAngles {
  double alpha_rad = 0.0;
  double beta_rad = 0.0;
};
AeroAngles aero_angles(const Eigen::Vector3d& vel_air_body_mps);
/// aero_angles(v).alpha_rad without the sideslip's asin.
double aero_alpha_rad(const Eigen::Vector3d& vel_air_body_mps);

/// T(alpha) of (2.45): stability-axis components to body-axis components (with the axis flips
/// of the aerodynamic frame). T(alpha, beta) of (2.47): aerodynamic-axis components to body axes.
Eigen::Matrix3d dcm_body_from_stability(double alpha_rad);
Eigen::Matrix3d dcm_body_from_aero(double alpha_rad, double beta_rad);

/// The cross-product matrix [a]x, with [a]x b = a x b.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

/// Wraps an angle to (-pi, pi].
double wrap_pi(double angle_rad);

}  // namespace fdm
