// Frames and rotations (fdm/rotations.h): spec 1.4.1 Euler matrices, quaternions, Euler angle
// extraction at and near gimbal lock, angle wrapping, aerodynamic angles and axes (2.45-2.49).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "fdm/rotations.h"

namespace {

using fdm::AeroAngles;
using fdm::EulerAngles;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// Elementary passive rotations of spec (1.1)-(1.3), written out here independently of the library.
Eigen::Matrix3d T_phi(double f) {
  Eigen::Matrix3d m;
  m << 1, 0, 0, 0, std::cos(f), std::sin(f), 0, -std::sin(f), std::cos(f);
  return m;
}
Eigen::Matrix3d T_theta(double t) {
  Eigen::Matrix3d m;
  m << std::cos(t), 0, -std::sin(t), 0, 1, 0, std::sin(t), 0, std::cos(t);
  return m;
}
Eigen::Matrix3d T_psi(double p) {
  Eigen::Matrix3d m;
  m << std::cos(p), std::sin(p), 0, -std::sin(p), std::cos(p), 0, 0, 0, 1;
  return m;
}

std::string str(const EulerAngles& e) {
  return "roll " + std::to_string(e.roll_rad / kDeg) + " pitch " + std::to_string(e.pitch_rad / kDeg) + " heading " +
         std::to_string(e.heading_rad / kDeg) + " deg";
}

std::vector<double> angle_grid(double lo_deg, double hi_deg, double step_deg) {
  std::vector<double> v;
  for (double a = lo_deg; a <= hi_deg + 1e-9; a += step_deg) v.push_back(a * kDeg);
  return v;
}

// Matrix products of unit-magnitude entries: each element is good to a few ulp, so 1e-15
// (about 5 ulp of 1) is the bound for a 3x3 product of three rotations.
constexpr double kMatTol = 1e-15;

TEST(Rotations, DcmIsProductOfElementaryRotations) {
  for (const double f : angle_grid(-180, 180, 30))
    for (const double t : angle_grid(-90, 90, 15))
      for (const double p : angle_grid(-180, 180, 45)) {
        const EulerAngles e{f, t, p};
        SCOPED_TRACE(str(e));
        const Eigen::Matrix3d expected = T_phi(f) * T_theta(t) * T_psi(p);
        const Eigen::Matrix3d T = fdm::dcm_body_from_reference(e);
        EXPECT_LE((T - expected).cwiseAbs().maxCoeff(), kMatTol);
        EXPECT_NEAR(T.determinant(), 1.0, 4 * kMatTol);
      }
}

// A passive matrix maps reference (NED) components to body components: check the physical
// meaning of heading, pitch and roll on simple cases.
TEST(Rotations, DcmPhysicalMeaning) {
  // Heading 90 deg (nose east): the reference x (north) is seen on the body's left, -y.
  Eigen::Vector3d n = fdm::dcm_body_from_reference({0, 0, 90 * kDeg}) * Eigen::Vector3d::UnitX();
  EXPECT_LE((n - Eigen::Vector3d(0, -1, 0)).norm(), kMatTol);
  // Pitch up 30 deg: gravity (reference +z) has a -sin(30) component along the body x axis.
  n = fdm::dcm_body_from_reference({0, 30 * kDeg, 0}) * Eigen::Vector3d::UnitZ();
  EXPECT_LE((n - Eigen::Vector3d(-0.5, 0, std::sqrt(3.0) / 2)).norm(), kMatTol);
  // Right roll 30 deg: gravity gets a +sin(30) component along body y (right wing down).
  n = fdm::dcm_body_from_reference({30 * kDeg, 0, 0}) * Eigen::Vector3d::UnitZ();
  EXPECT_LE((n - Eigen::Vector3d(0, 0.5, std::sqrt(3.0) / 2)).norm(), kMatTol);
}

TEST(Rotations, QuaternionMatchesTransposedDcm) {
  for (const double f : angle_grid(-180, 180, 30))
    for (const double t : angle_grid(-90, 90, 15))
      for (const double p : angle_grid(-180, 180, 45)) {
        const EulerAngles e{f, t, p};
        SCOPED_TRACE(str(e));
        const Eigen::Quaterniond q = fdm::quaternion_from_euler(e);
        EXPECT_NEAR(q.norm(), 1.0, 1e-15);
        // Quaternion-to-matrix adds a few roundings: 4 ulp-ish more than the product above.
        EXPECT_LE((q.toRotationMatrix() - fdm::dcm_body_from_reference(e).transpose()).cwiseAbs().maxCoeff(),
                  2 * kMatTol);
      }
}

// Euler angles -> matrix (or quaternion) -> Euler angles. Away from the singularity the angles
// come back to ~1e-15 rad; near it (cos theta = c) the individual angles depend on matrix entries
// of size c, so their error grows as ulp/c (~1e-8 rad at c = 1e-8) and only the rotation itself is
// meaningful: so the rotation matrices are compared everywhere, the angles only for c > 1e-6.
// Within 1e-9 rad of +-90 deg (and exactly at it) the library gives the whole rotation about the
// vertical to heading.
TEST(Rotations, EulerRoundTripIncludingGimbalLock) {
  std::vector<double> pitches = angle_grid(-85, 85, 5);
  for (const double off : {0.0, 1e-10, 1e-9, 1e-8, 1e-7, 1e-3}) {
    pitches.push_back(kPi / 2 - off);
    pitches.push_back(-kPi / 2 + off);
  }
  for (const double t : pitches)
    for (const double f : angle_grid(-170, 180, 25))
      for (const double p : angle_grid(-170, 180, 35)) {
        const EulerAngles e{f, t, p};
        SCOPED_TRACE(str(e));
        const Eigen::Matrix3d T = fdm::dcm_body_from_reference(e);
        const EulerAngles back = fdm::euler_from_dcm(T);
        const EulerAngles back_q = fdm::euler_from_quaternion(fdm::quaternion_from_euler(e));
        const double c = std::cos(t);
        // The rotation is always reproduced: to rounding (entries O(1), 1e-14 is ~50 ulp) except
        // within the library's 1e-9 gimbal-lock band, where roll is set to zero and the part of
        // the rotation that depends on psi + phi (theta = +90) through entries of size cos theta is
        // dropped: up to 2 cos theta per entry.
        const double mat_tol = 1e-14 + (c < 1.1e-9 ? 2.0 * c : 0.0);
        EXPECT_LE((fdm::dcm_body_from_reference(back) - T).cwiseAbs().maxCoeff(), mat_tol);
        EXPECT_LE((fdm::dcm_body_from_reference(back_q) - T).cwiseAbs().maxCoeff(), mat_tol);
        // Pitch is atan2-based and always accurate; the output ranges are as documented.
        EXPECT_NEAR(back.pitch_rad, t, 1e-12);
        EXPECT_GT(back.heading_rad, -kPi);
        EXPECT_LE(back.heading_rad, kPi);
        if (c > 1e-6) {
          const double tol = 1e-15 / c * 10;  // a few ulp of the entries divided by cos(theta)
          EXPECT_NEAR(fdm::wrap_pi(back.roll_rad - f), 0.0, tol);
          EXPECT_NEAR(fdm::wrap_pi(back.heading_rad - p), 0.0, tol);
          EXPECT_NEAR(fdm::wrap_pi(back_q.roll_rad - f), 0.0, tol);
          EXPECT_NEAR(fdm::wrap_pi(back_q.heading_rad - p), 0.0, tol);
        }
      }
}

// Exactly at gimbal lock only heading - roll (pitch +90) or heading + roll (pitch -90) is defined.
TEST(Rotations, GimbalLockCombination) {
  const EulerAngles up{20 * kDeg, kPi / 2, 50 * kDeg};
  const EulerAngles b = fdm::euler_from_dcm(fdm::dcm_body_from_reference(up));
  EXPECT_NEAR(b.pitch_rad, kPi / 2, 1e-15);
  EXPECT_NEAR(fdm::wrap_pi(b.heading_rad - b.roll_rad), 30 * kDeg, 1e-14);
  const EulerAngles down{20 * kDeg, -kPi / 2, 50 * kDeg};
  const EulerAngles d = fdm::euler_from_dcm(fdm::dcm_body_from_reference(down));
  EXPECT_NEAR(d.pitch_rad, -kPi / 2, 1e-15);
  EXPECT_NEAR(fdm::wrap_pi(d.heading_rad + d.roll_rad), 70 * kDeg, 1e-14);
}

TEST(Rotations, WrapPi) {
  EXPECT_DOUBLE_EQ(fdm::wrap_pi(0.0), 0.0);
  EXPECT_DOUBLE_EQ(fdm::wrap_pi(kPi), kPi);        // pi stays pi: the interval is (-pi, pi]
  EXPECT_DOUBLE_EQ(fdm::wrap_pi(-kPi), kPi);       // -pi maps to +pi
  // 3 pi is not representable: its rounding may land either side of the branch cut.
  EXPECT_NEAR(std::abs(fdm::wrap_pi(3 * kPi)), kPi, 1e-15);
  EXPECT_NEAR(std::abs(fdm::wrap_pi(-3 * kPi)), kPi, 1e-15);
  EXPECT_NEAR(fdm::wrap_pi(2 * kPi), 0.0, 1e-15);
  EXPECT_NEAR(fdm::wrap_pi(1.5 * kPi), -0.5 * kPi, 1e-15);
  EXPECT_NEAR(fdm::wrap_pi(-1.5 * kPi), 0.5 * kPi, 1e-15);
  EXPECT_NEAR(fdm::wrap_pi(100.0), 100.0 - 32 * kPi, 1e-13);  // fmod of 100 is exact; 32 pi rounds
  for (double a = -50.0; a <= 50.0; a += 0.37) {
    const double w = fdm::wrap_pi(a);
    EXPECT_GT(w, -kPi) << a;
    EXPECT_LE(w, kPi) << a;
    EXPECT_NEAR(std::sin(w), std::sin(a), 1e-13) << a;  // same angle modulo 2 pi
    EXPECT_NEAR(std::cos(w), std::cos(a), 1e-13) << a;
  }
}

TEST(Rotations, AeroAnglesOfKnownVectors) {
  // Zero airspeed: both zero by definition, no NaN.
  AeroAngles a = fdm::aero_angles(Eigen::Vector3d::Zero());
  EXPECT_EQ(a.alpha_rad, 0.0);
  EXPECT_EQ(a.beta_rad, 0.0);
  // Straight along the nose.
  a = fdm::aero_angles({50, 0, 0});
  EXPECT_EQ(a.alpha_rad, 0.0);
  EXPECT_EQ(a.beta_rad, 0.0);
  // u = w: alpha = 45 deg; v = 0: beta = 0.
  a = fdm::aero_angles({10, 0, 10});
  EXPECT_NEAR(a.alpha_rad, kPi / 4, 1e-15);
  EXPECT_EQ(a.beta_rad, 0.0);
  // Wind from the right (v > 0): beta positive, asin(v / V).
  a = fdm::aero_angles({3, 4, 0});
  EXPECT_EQ(a.alpha_rad, 0.0);
  EXPECT_NEAR(a.beta_rad, std::asin(0.8), 1e-15);
  // General vector: alpha = atan2(w, u), beta = asin(v / V).
  const Eigen::Vector3d v(60.0, -7.0, 9.0);
  a = fdm::aero_angles(v);
  EXPECT_NEAR(a.alpha_rad, std::atan2(9.0, 60.0), 1e-15);
  EXPECT_NEAR(a.beta_rad, std::asin(-7.0 / v.norm()), 1e-15);
  // Flying backwards and belly-first: alpha covers (-pi, pi].
  a = fdm::aero_angles({-10, 0, 0});
  EXPECT_NEAR(std::abs(a.alpha_rad), kPi, 1e-15);
  a = fdm::aero_angles({0, 0, -5});
  EXPECT_NEAR(a.alpha_rad, -kPi / 2, 1e-15);
  // Pure side velocity: beta = +-90 deg (asin clamped, no NaN from rounding of v/V).
  a = fdm::aero_angles({0, 1e-3, 0});
  EXPECT_NEAR(a.beta_rad, kPi / 2, 1e-15);
}

// Velocity reconstruction: V (cos a cos b, sin b, sin a cos b) gives back alpha and beta.
TEST(Rotations, AeroAnglesInvertTheFreestreamParametrisation) {
  for (const double al : angle_grid(-170, 180, 10))
    for (const double be : angle_grid(-80, 80, 10)) {
      const Eigen::Vector3d v =
          75.0 * Eigen::Vector3d(std::cos(al) * std::cos(be), std::sin(be), std::sin(al) * std::cos(be));
      const AeroAngles a = fdm::aero_angles(v);
      EXPECT_NEAR(fdm::wrap_pi(a.alpha_rad - al), 0.0, 1e-13) << al << " " << be;
      EXPECT_NEAR(a.beta_rad, be, 1e-13) << al << " " << be;
    }
}

// The aerodynamic axes of spec 1.2.3 / (2.47): x_a along the freestream (the air flowing past the
// aircraft, i.e. opposite to the aircraft's air-relative velocity V), z_a in the plane of symmetry
// pointing up, y_a completing a right-handed frame. T(alpha, beta) maps aerodynamic components to
// body components. Hence with the spec's signs a drag D > 0 is the force (+D, 0, 0)_a, and
// T * (-1, 0, 0) is the unit vector ALONG V (not opposite): the spec puts drag on +x_a, which is
// why its x_a is the freestream direction rather than the flight direction.
TEST(Rotations, AerodynamicAxesPhysicalMeaning) {
  for (const double al : angle_grid(-60, 60, 10))
    for (const double be : angle_grid(-40, 40, 10)) {
      SCOPED_TRACE("alpha " + std::to_string(al / kDeg) + " beta " + std::to_string(be / kDeg));
      const Eigen::Matrix3d T = fdm::dcm_body_from_aero(al, be);
      EXPECT_LE((T * T.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), kMatTol * 4);
      EXPECT_NEAR(T.determinant(), 1.0, kMatTol * 4);  // a proper rotation: the axes are right-handed

      const Eigen::Vector3d v_hat(std::cos(al) * std::cos(be), std::sin(be), std::sin(al) * std::cos(be));
      // A drag force along +x_a expressed in body axes opposes the velocity...
      EXPECT_LE((T * Eigen::Vector3d(1, 0, 0) + v_hat).norm(), kMatTol * 4);
      // ...so -x_a is along it.
      EXPECT_LE((T * Eigen::Vector3d(-1, 0, 0) - v_hat).norm(), kMatTol * 4);
      // Lift along +z_a: perpendicular to V, in the plane of symmetry (no body-y component) and
      // upward (negative body-z component) for |alpha| < 90 deg.
      const Eigen::Vector3d lift = T * Eigen::Vector3d(0, 0, 1);
      EXPECT_NEAR(lift.dot(v_hat), 0.0, kMatTol * 4);
      EXPECT_EQ(lift.y(), 0.0);
      EXPECT_LT(lift.z(), 0.0);
      // The aerodynamic angles of the body velocity along -x_a are (alpha, beta) again.
      const AeroAngles back = fdm::aero_angles(T * Eigen::Vector3d(-100.0, 0, 0));
      EXPECT_NEAR(back.alpha_rad, al, 1e-13);
      EXPECT_NEAR(back.beta_rad, be, 1e-13);
      // (2.47) is the product (2.45) * (2.46), with T(beta) written out here.
      Eigen::Matrix3d T_beta;
      T_beta << std::cos(be), std::sin(be), 0, -std::sin(be), std::cos(be), 0, 0, 0, 1;
      EXPECT_LE((T - fdm::dcm_body_from_stability(al) * T_beta).cwiseAbs().maxCoeff(), kMatTol * 4);
    }
  // Stability axes (2.45) = the x/z flip of the aerodynamic axes at beta = 0.
  Eigen::Matrix3d flip = Eigen::Vector3d(-1, 1, -1).asDiagonal();
  for (const double al : angle_grid(-90, 90, 15)) {
    Eigen::Matrix3d R;  // passive y rotation of spec (2.45)'s right-hand factor
    R << std::cos(al), 0, -std::sin(al), 0, 1, 0, std::sin(al), 0, std::cos(al);
    EXPECT_LE((fdm::dcm_body_from_stability(al) - flip * R).cwiseAbs().maxCoeff(), kMatTol);
  }
}

TEST(Rotations, SkewIsCrossProduct) {
  const Eigen::Vector3d a(1.5, -2.0, 0.25), b(-0.5, 3.0, 7.0);
  EXPECT_LE((fdm::skew(a) * b - a.cross(b)).norm(), 1e-14);
  EXPECT_LE((fdm::skew(a) + fdm::skew(a).transpose()).norm(), 0.0);
}

}  // namespace
