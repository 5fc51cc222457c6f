#include "fdm/mass.h"

#include <cmath>
#include <optional>
#include <stdexcept>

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
  add_point_mass(m, r, skew(r) * skew(r));  // (2.210) with I0 = 0, see inertia_about_origin
}

void MassSums::add_point_mass(double m, const Eigen::Vector3d& r, const Eigen::Matrix3d& rr) {
  mass_kg += m;
  first_moment_kgm += m * r;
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

std::optional<Eigen::Matrix3d> symmetric_positive_definite_inverse(const Eigen::Matrix3d& A) {
  // The adjugate of A = [[a b c] [b d e] [c e f]] over its determinant (Cramer's rule): eighteen
  // products and one division, where a Cholesky factorisation and its two triangular solves take
  // three square roots and three divisions in a chain. Its forward error is of the order of
  // cond(A) eps, as the factorisation's, if with a constant ten times larger (tested), and an
  // inertia about the centre of mass is well conditioned: the C172's 1.8, the R44's 3.0 (from their
  // files), a rod thirty times longer than thick about 600.
  const double a = A(0, 0), b = A(0, 1), c = A(0, 2), d = A(1, 1), e = A(1, 2), f = A(2, 2);
  const double m00 = d * f - e * e, m01 = c * e - b * f, m02 = b * e - c * d;
  const double det = a * m00 + b * m01 + c * m02;
  // Sylvester's criterion: positive definite exactly when the leading principal minors are positive.
  if (!(a > 0.0 && a * d - b * b > 0.0 && det > 0.0) || !std::isfinite(det)) return std::nullopt;
  const double r = 1.0 / det;
  Eigen::Matrix3d X;
  X(0, 0) = m00 * r;
  X(1, 1) = (a * f - c * c) * r;
  X(2, 2) = (a * d - b * b) * r;
  X(0, 1) = X(1, 0) = m01 * r;  // symmetric by construction
  X(0, 2) = X(2, 0) = m02 * r;
  X(1, 2) = X(2, 1) = (b * c - a * e) * r;
  return X;
}

MassProperties MassProperties::from_sums_unchecked(double mass_kg, const Eigen::Vector3d& first_moment_kgm,
                                                   const Eigen::Matrix3d& inertia_kgm2) {
  MassProperties p;
  p.mass_kg = mass_kg;
  p.first_moment_kgm = first_moment_kgm;
  p.inertia_kgm2 = inertia_kgm2;
  // M of (2.24) is [[m 1, -[S]x], [[S]x, I_b]]. Its inverse by blocks, with the Schur complement
  // of m 1, I_b + [S]x^2 / m = I_cm (the inertia about the centre of mass, Steiner backwards):
  //   M^-1 = [[1/m + [S]x J [S]x^T / m^2, [S]x J / m], [-J [S]x / m, J]],  J = I_cm^-1.
  // One 3x3 inverse instead of a 6x6 one: this runs once per step while fuel burns. M is
  // positive definite exactly when m > 0 and I_cm is.
  if (!(mass_kg > 0.0)) throw std::invalid_argument("the total mass must be positive");
  const double per_kg = 1.0 / mass_kg;
  const Eigen::Matrix3d s_cross = skew(first_moment_kgm);
  // [S]x^2 is exactly symmetric in floating point (see inertia_about_origin), so I_cm is too.
  const Eigen::Matrix3d inertia_cm = inertia_kgm2 + (s_cross * s_cross) * per_kg;
  const std::optional<Eigen::Matrix3d> J = symmetric_positive_definite_inverse(inertia_cm);
  if (!J) throw std::invalid_argument("the inertia tensor about the body origin is not positive definite");
  const Eigen::Matrix3d sj_m = (s_cross * *J) * per_kg;  // [S]x J / m
  auto& inv = p.generalized_mass_inverse;
  inv.topLeftCorner<3, 3>() = per_kg * Eigen::Matrix3d::Identity() - (sj_m * s_cross) * per_kg;
  inv.topRightCorner<3, 3>() = sj_m;
  inv.bottomLeftCorner<3, 3>() = sj_m.transpose();  // -J [S]x / m: J symmetric, [S]x skew
  inv.bottomRightCorner<3, 3>() = *J;
  return p;
}

}  // namespace fdm
