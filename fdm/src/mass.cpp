#include "fdm/mass.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "fdm/rotations.h"

namespace fdm {

Eigen::Matrix3d inertia_tensor(double ixx, double iyy, double izz, double ixy, double ixz, double iyz) {
  Eigen::Matrix3d i;
  i << ixx, -ixy, -ixz, -ixy, iyy, -iyz, -ixz, -iyz, izz;
  return i;
}

Eigen::Matrix3d inertia_about_origin(const MassElement& e) {
  const Eigen::Vector3d& r = e.cm_body_m;
  // (2.210): I0 + m [ (y^2+z^2) -xy -xz ; -yx (x^2+z^2) -yz ; -zx -zy (x^2+y^2) ] = I0 - m [r]x^2
  // [r]x^2 is evaluated on its own: it is exactly symmetric in floating point, whereas
  // m * [r]x * [r]x (which Eigen evaluates as (m [r]x) [r]x even when parenthesised) is not,
  // since (m y) x != (m x) y, and the inertia tensor must be symmetric.
  const Eigen::Matrix3d rr = skew(r) * skew(r);
  return e.inertia_cm_kgm2 - e.mass_kg * rr;
}

Eigen::Matrix<double, 6, 6> generalized_mass_matrix(double m, const Eigen::Vector3d& s, const Eigen::Matrix3d& i) {
  Eigen::Matrix<double, 6, 6> M;
  M.topLeftCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
  M.topRightCorner<3, 3>() = -skew(s);    // rows 1-3 of (2.24): omega_dot x S = -[S]x omega_dot
  M.bottomLeftCorner<3, 3>() = skew(s);   // rows 4-6: S x V_dot
  M.bottomRightCorner<3, 3>() = i;
  return M;
}

void MassSums::add(const MassElement& e) {
  mass_kg += e.mass_kg;
  first_moment_kgm += e.mass_kg * e.cm_body_m;
  inertia_kgm2 += inertia_about_origin(e);
}

void MassSums::add_point_mass(double m, const Eigen::Vector3d& r) {
  mass_kg += m;
  first_moment_kgm += m * r;
  const Eigen::Matrix3d rr = skew(r) * skew(r);  // (2.210) with I0 = 0, see inertia_about_origin
  inertia_kgm2 -= m * rr;
}

MassProperties MassProperties::from_elements(const std::vector<MassElement>& elements) {
  MassSums sums;
  for (const auto& e : elements) sums.add(e);
  return sums.properties();
}

MassProperties MassProperties::from_sums(double mass_kg, const Eigen::Vector3d& first_moment_kgm,
                                         const Eigen::Matrix3d& inertia_kgm2) {
  if (!(mass_kg > 0.0)) throw std::invalid_argument("the total mass must be positive");
  // M is positive definite exactly when the inertia about the centre of mass, I_b + [S]x^2 / m
  // (Steiner's theorem backwards), is. That is computed by cancellation from numbers of the size
  // of trace(I_b), so a singular distribution (one point mass, or any masses on one line) comes
  // out with rounding-level eigenvalues of either sign, which the Cholesky factorisation below
  // accepts when they happen to be positive. Require the smallest principal moment about the
  // centre of mass to be clearly above that rounding (1e-10 of the trace is ~1e6 ulp).
  const Eigen::Matrix3d s_cross = skew(first_moment_kgm);
  const Eigen::Matrix3d s_cross2 = s_cross * s_cross;
  const Eigen::Matrix3d inertia_cm = inertia_kgm2 + s_cross2 / mass_kg;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(inertia_cm, Eigen::EigenvaluesOnly);
  if (principal.info() != Eigen::Success ||
      !(principal.eigenvalues().minCoeff() > 1e-10 * std::abs(inertia_kgm2.trace())))
    throw std::invalid_argument("the inertia tensor about the centre of mass is not positive definite");
  return from_sums_unchecked(mass_kg, first_moment_kgm, inertia_kgm2);
}

MassProperties MassProperties::from_sums_unchecked(double mass_kg, const Eigen::Vector3d& first_moment_kgm,
                                                   const Eigen::Matrix3d& inertia_kgm2) {
  MassProperties p;
  p.mass_kg = mass_kg;
  p.first_moment_kgm = first_moment_kgm;
  p.inertia_kgm2 = inertia_kgm2;
  const Eigen::Matrix<double, 6, 6> M = generalized_mass_matrix(mass_kg, first_moment_kgm, inertia_kgm2);
  const Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt(M);  // M is symmetric positive definite
  if (llt.info() != Eigen::Success)
    throw std::invalid_argument("the inertia tensor about the body origin is not positive definite");
  p.generalized_mass_inverse = llt.solve(Eigen::Matrix<double, 6, 6>::Identity());
  return p;
}

}  // namespace fdm
