#pragma once
// Rigid-body equations of motion over a rotating ellipsoidal Earth (spec 2.2, extended).
//
// State: the body origin's ECEF position, the attitude of the body relative to ECEF, the
// velocity of the body origin relative to the Earth in body axes (the spec's u, v, w), and the
// angular velocity of the body relative to inertial space in body axes (p, q, r).
//
// The spec's dynamic equations (2.19)-(2.25) are written for a non-rotating Earth. On a rotating
// Earth the inertial acceleration of the body origin O is (Stevens & Lewis [9], sec. 1.6)
//   a_O = dV/dt|body + (omega_bi + omega_ie) x V + omega_ie x (omega_ie x r_O),
// with omega_ie the Earth rate. Using it in the momentum equations of a body whose origin is not
// its centre of mass gives the spec's generalized mass matrix (2.24) unchanged and the right-hand
// side
//   F - m [(omega_bi + omega_ie) x V + omega_ie x (omega_ie x r_O)] - omega_bi x (omega_bi x S)
//   Q_O - omega_bi x (I omega_bi) - S x [(omega_bi + omega_ie) x V + omega_ie x (omega_ie x r_O)],
// which reduces to (2.23) when omega_ie = 0 (by the Jacobi identity). F and Q_O include gravity,
// applied at the centre of mass.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fdm/earth_model.h"
#include "fdm/mass.h"

namespace fdm {

/// The continuous states of a vehicle's components (ForceModel), integrated with the rigid body.
/// Fixed capacity, so that copying a state for an RK4 stage never allocates.
inline constexpr int kMaxComponentStates = 32;
using ComponentStates = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxComponentStates, 1>;

struct RigidBodyState {
  Eigen::Vector3d pos_ecef_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond att_ecef = Eigen::Quaterniond::Identity();  // body relative to ECEF (active)
  Eigen::Vector3d vel_body_mps = Eigen::Vector3d::Zero();        // relative to the Earth
  Eigen::Vector3d omega_body_rps = Eigen::Vector3d::Zero();      // relative to inertial space
  ComponentStates components;  // the components' continuous states (shaft speeds, ...), often none
};

struct RigidBodyDerivative {
  Eigen::Vector3d pos_ecef_dot = Eigen::Vector3d::Zero();
  Eigen::Vector4d att_ecef_dot = Eigen::Vector4d::Zero();  // (w, x, y, z)
  Eigen::Vector3d vel_body_dot = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_body_dot = Eigen::Vector3d::Zero();
  ComponentStates components_dot;
};

/// Forces and moments about the body origin in body axes, gravity excluded.
struct ForcesMoments {
  Eigen::Vector3d force_body_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_body_Nm = Eigen::Vector3d::Zero();
  ForcesMoments& operator+=(const ForcesMoments& o) {
    force_body_N += o.force_body_N;
    moment_body_Nm += o.moment_body_Nm;
    return *this;
  }
};

/// The state advanced along a derivative by h seconds (one Euler sub-step of RK4).
RigidBodyState advance(const RigidBodyState& s, const RigidBodyDerivative& d, double h);

/// Weighted sum of the four RK4 slopes (2.32): (k1 + 2 k2 + 2 k3 + k4) / 6.
RigidBodyDerivative rk4_slope(const RigidBodyDerivative& k1, const RigidBodyDerivative& k2,
                              const RigidBodyDerivative& k3, const RigidBodyDerivative& k4);

/// The state derivative: (2.25) for u, v, w, p, q, r and the kinematics (2.26), (2.28) in ECEF.
RigidBodyDerivative rigid_body_derivative(const RigidBodyState& s, const MassProperties& mass,
                                          const ForcesMoments& applied, const EarthModel& earth);
/// The same, given the attitude matrix T_ecef_from_body of the normalized quaternion (computed
/// once per evaluation by flight_conditions).
RigidBodyDerivative rigid_body_derivative(const RigidBodyState& s, const Eigen::Matrix3d& T_ecef_from_body,
                                          const MassProperties& mass, const ForcesMoments& applied,
                                          const EarthModel& earth);

/// Angular velocity of the body relative to the Earth, body axes.
Eigen::Vector3d omega_body_wrt_earth(const RigidBodyState& s, const EarthModel& earth);

}  // namespace fdm
