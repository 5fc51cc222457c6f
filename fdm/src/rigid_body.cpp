#include "fdm/rigid_body.h"

namespace fdm {
namespace {
Eigen::Vector4d coeffs_wxyz(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }
}  // namespace

RigidBodyState advance(const RigidBodyState& s, const RigidBodyDerivative& d, double h) {
  RigidBodyState out;
  out.pos_ecef_m = s.pos_ecef_m + h * d.pos_ecef_dot;
  const Eigen::Vector4d q = coeffs_wxyz(s.att_ecef) + h * d.att_ecef_dot;
  out.att_ecef = Eigen::Quaterniond(q(0), q(1), q(2), q(3));
  out.vel_body_mps = s.vel_body_mps + h * d.vel_body_dot;
  out.omega_body_rps = s.omega_body_rps + h * d.omega_body_dot;
  out.components = s.components + h * d.components_dot;
  return out;
}

RigidBodyDerivative rk4_slope(const RigidBodyDerivative& k1, const RigidBodyDerivative& k2,
                              const RigidBodyDerivative& k3, const RigidBodyDerivative& k4) {
  constexpr double sixth = 1.0 / 6.0;
  RigidBodyDerivative d;
  d.pos_ecef_dot = sixth * (k1.pos_ecef_dot + 2.0 * (k2.pos_ecef_dot + k3.pos_ecef_dot) + k4.pos_ecef_dot);
  d.att_ecef_dot = sixth * (k1.att_ecef_dot + 2.0 * (k2.att_ecef_dot + k3.att_ecef_dot) + k4.att_ecef_dot);
  d.vel_body_dot = sixth * (k1.vel_body_dot + 2.0 * (k2.vel_body_dot + k3.vel_body_dot) + k4.vel_body_dot);
  d.omega_body_dot =
      sixth * (k1.omega_body_dot + 2.0 * (k2.omega_body_dot + k3.omega_body_dot) + k4.omega_body_dot);
  d.components_dot =
      sixth * (k1.components_dot + 2.0 * (k2.components_dot + k3.components_dot) + k4.components_dot);
  return d;
}

Eigen::Vector3d omega_body_wrt_earth(const RigidBodyState& s, const EarthModel& earth) {
  // The stage states of RK4 are not unit quaternions; use the rotation they stand for.
  const Eigen::Matrix3d T_body_from_ecef = s.att_ecef.normalized().toRotationMatrix().transpose();
  return s.omega_body_rps - T_body_from_ecef * earth.omega_ecef_rps();
}

RigidBodyDerivative rigid_body_derivative(const RigidBodyState& s, const MassProperties& mass,
                                          const ForcesMoments& applied, const EarthModel& earth) {
  return rigid_body_derivative(s, s.att_ecef.normalized().toRotationMatrix(), mass, applied, earth);
}

RigidBodyDerivative rigid_body_derivative(const RigidBodyState& s, const Eigen::Matrix3d& T_ecef_from_body,
                                          const MassProperties& mass, const ForcesMoments& applied,
                                          const EarthModel& earth) {
  const Eigen::Matrix3d T_body_from_ecef = T_ecef_from_body.transpose();

  const Eigen::Vector3d& v = s.vel_body_mps;
  const Eigen::Vector3d& w = s.omega_body_rps;
  const Eigen::Vector3d w_ie = earth.omega_body_rps(T_ecef_from_body);
  const Eigen::Vector3d r_body = T_body_from_ecef * s.pos_ecef_m;
  const Eigen::Vector3d& S = mass.first_moment_kgm;

  // Inertial acceleration of the origin, less dV/dt|body (header comment).
  const Eigen::Vector3d a_origin = (w + w_ie).cross(v) + w_ie.cross(w_ie.cross(r_body));
  // Gravitation acts at the centre of mass: evaluate the field there, not at the origin.
  const Eigen::Vector3d cm_ecef = s.pos_ecef_m + T_ecef_from_body * (S / mass.mass_kg);
  const Eigen::Vector3d g_body = T_body_from_ecef * earth.gravitation_ecef(cm_ecef);

  Eigen::Matrix<double, 6, 1> rhs;  // (2.23) on a rotating Earth
  rhs.head<3>() = applied.force_body_N + mass.mass_kg * g_body - mass.mass_kg * a_origin - w.cross(w.cross(S));
  rhs.tail<3>() = applied.moment_body_Nm + S.cross(g_body) - w.cross(mass.inertia_kgm2 * w) - S.cross(a_origin);
  const Eigen::Matrix<double, 6, 1> s_dot = mass.generalized_mass_inverse * rhs;  // (2.25)

  RigidBodyDerivative d;
  d.vel_body_dot = s_dot.head<3>();
  d.omega_body_dot = s_dot.tail<3>();
  d.pos_ecef_dot = T_ecef_from_body * v;  // (2.26), in ECEF axes
  const Eigen::Vector3d w_be = w - w_ie;  // the attitude is relative to the rotating Earth
  // (2.28): q_dot = 1/2 q (x) [0, omega], with the unnormalized stage quaternion.
  const Eigen::Quaterniond& qs = s.att_ecef;
  d.att_ecef_dot = 0.5 * Eigen::Vector4d(-qs.x() * w_be.x() - qs.y() * w_be.y() - qs.z() * w_be.z(),
                                         qs.w() * w_be.x() + qs.y() * w_be.z() - qs.z() * w_be.y(),
                                         qs.w() * w_be.y() + qs.z() * w_be.x() - qs.x() * w_be.z(),
                                         qs.w() * w_be.z() + qs.x() * w_be.y() - qs.y() * w_be.x());
  return d;
}

}  // namespace fdm
