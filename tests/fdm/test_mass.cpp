// Mass and inertia (fdm/mass.h), spec 2.7 and the generalized mass matrix (2.24).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "fdm/mass.h"

namespace {

using fdm::MassElement;
using fdm::MassProperties;

// Sums and products of O(1..1e4) numbers: 1e-12 relative to the largest entry is a few ulp.
double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

TEST(Mass, InertiaTensorSignConvention) {
  // (2.20): off-diagonal terms are minus the products of inertia.
  Eigen::Matrix3d expected;
  expected << 10, -1, -2, -1, 20, -3, -2, -3, 30;
  EXPECT_EQ(fdm::inertia_tensor(10, 20, 30, 1, 2, 3), expected);
}

// Steiner's theorem (2.210), worked by hand: m = 2 kg at r = (1, 2, 3) m with I0 = diag(1, 2, 3)
// plus a product of inertia Ixz = 0.5:
//   y^2+z^2 = 13, x^2+z^2 = 10, x^2+y^2 = 5, xy = 2, xz = 3, yz = 6
//   I = I0 + 2 [13 -2 -3; -2 10 -6; -3 -6 5]
//     = [1+26, -4, -0.5-6; -4, 2+20, -12; -6.5, -12, 3+10]
TEST(Mass, SteinerHandComputedCase) {
  MassElement e;
  e.mass_kg = 2.0;
  e.cm_body_m = {1.0, 2.0, 3.0};
  e.inertia_cm_kgm2 = fdm::inertia_tensor(1.0, 2.0, 3.0, 0.0, 0.5, 0.0);
  Eigen::Matrix3d expected;
  expected << 27.0, -4.0, -6.5, -4.0, 22.0, -12.0, -6.5, -12.0, 13.0;
  EXPECT_LE(max_abs(fdm::inertia_about_origin(e) - expected), 1e-12);
  // A point mass (I0 = 0) on the x axis adds nothing to Ixx and m x^2 to Iyy and Izz.
  MassElement p;
  p.mass_kg = 3.0;
  p.cm_body_m = {-2.0, 0.0, 0.0};
  EXPECT_LE(max_abs(fdm::inertia_about_origin(p) - Eigen::Vector3d(0.0, 12.0, 12.0).asDiagonal().toDenseMatrix()),
            1e-12);
}

TEST(Mass, FromElementsSumsMassFirstMomentAndCentre) {
  std::vector<MassElement> parts(3);
  parts[0] = {"structure", 1000.0, {0.5, 0.0, -0.1}, fdm::inertia_tensor(1200, 1800, 2600, 0, 40, 0)};
  parts[1] = {"pilot", 80.0, {-0.3, -0.35, 0.2}, Eigen::Matrix3d::Zero()};
  parts[2] = {"fuel", 120.0, {0.1, 0.0, -0.4}, Eigen::Matrix3d::Zero()};
  const MassProperties mp = MassProperties::from_elements(parts);
  EXPECT_DOUBLE_EQ(mp.mass_kg, 1200.0);
  // (2.212): S = 1000 (0.5, 0, -0.1) + 80 (-0.3, -0.35, 0.2) + 120 (0.1, 0, -0.4)
  //            = (500 - 24 + 12, -28, -100 + 16 - 48) = (488, -28, -132) kg m
  const Eigen::Vector3d S(488.0, -28.0, -132.0);
  EXPECT_LE((mp.first_moment_kgm - S).norm(), 1e-12 * 500);
  // (2.213): r_cm = S / m.
  EXPECT_LE((mp.cm_body_m() - S / 1200.0).norm(), 1e-15);
  // (2.211): the sum of the three Steiner terms.
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  for (const auto& p : parts) I += fdm::inertia_about_origin(p);
  EXPECT_LE(max_abs(mp.inertia_kgm2 - I), 1e-12 * 3000);
  EXPECT_LE(max_abs(mp.inertia_kgm2 - mp.inertia_kgm2.transpose()), 0.0);
}

// The generalized mass matrix (2.24), written out here element by element from the spec.
TEST(Mass, GeneralizedMassMatrixAndInverse) {
  std::vector<MassElement> parts(2);
  parts[0] = {"airframe", 1100.0, {0.2, 0.01, -0.05}, fdm::inertia_tensor(1285, 1825, 2667, 3, 65, -2)};
  parts[1] = {"payload", 150.0, {-0.6, 0.3, 0.25}, Eigen::Matrix3d::Zero()};
  const MassProperties mp = MassProperties::from_elements(parts);
  const double m = mp.mass_kg;
  const Eigen::Vector3d s = mp.first_moment_kgm;
  const Eigen::Matrix3d& I = mp.inertia_kgm2;
  const double Sx = s.x(), Sy = s.y(), Sz = s.z();
  Eigen::Matrix<double, 6, 6> expected;
  expected << m, 0, 0, 0, Sz, -Sy,
              0, m, 0, -Sz, 0, Sx,
              0, 0, m, Sy, -Sx, 0,
              0, -Sz, Sy, I(0, 0), I(0, 1), I(0, 2),
              Sz, 0, -Sx, I(1, 0), I(1, 1), I(1, 2),
              -Sy, Sx, 0, I(2, 0), I(2, 1), I(2, 2);
  const Eigen::Matrix<double, 6, 6> M = fdm::generalized_mass_matrix(m, s, I);
  EXPECT_EQ(M, expected);
  EXPECT_EQ(M, M.transpose());
  // M M^-1 = 1: the matrix is well conditioned (entries 1e2..3e3, cond ~ 30), so the product is
  // exact to cond * eps * a few ~ 1e-14; 1e-12 as required.
  const Eigen::Matrix<double, 6, 6> eye = M * mp.generalized_mass_inverse;
  EXPECT_LE(max_abs(eye - Eigen::Matrix<double, 6, 6>::Identity()), 1e-12);
  EXPECT_LE(max_abs(mp.generalized_mass_inverse * M - Eigen::Matrix<double, 6, 6>::Identity()), 1e-12);
}

TEST(Mass, InvalidMassPropertiesThrow) {
  // No elements, zero total mass, negative total mass.
  EXPECT_THROW(MassProperties::from_elements({}), std::invalid_argument);
  EXPECT_THROW(MassProperties::from_elements({{"a", 0.0, {1, 0, 0}, Eigen::Matrix3d::Identity()}}),
               std::invalid_argument);
  EXPECT_THROW(MassProperties::from_elements({{"a", 5.0, {0, 0, 0}, Eigen::Matrix3d::Identity()},
                                              {"b", -5.0, {1, 0, 0}, Eigen::Matrix3d::Zero()}}),
               std::invalid_argument);
  EXPECT_THROW(MassProperties::from_elements({{"a", -1.0, {0, 0, 0}, Eigen::Matrix3d::Identity()}}),
               std::invalid_argument);
  // Non-positive-definite inertia: a negative moment, and a point mass at the origin (zero inertia).
  EXPECT_THROW(MassProperties::from_elements({{"a", 10.0, {0, 0, 0}, fdm::inertia_tensor(-1, 2, 3, 0, 0, 0)}}),
               std::invalid_argument);
  EXPECT_THROW(MassProperties::from_elements({{"a", 10.0, {0, 0, 0}, Eigen::Matrix3d::Zero()}}),
               std::invalid_argument);
  // Products of inertia too large for the moments: eigenvalues 1 +- 2 (one negative).
  EXPECT_THROW(MassProperties::from_elements({{"a", 10.0, {0, 0, 0}, fdm::inertia_tensor(1, 1, 1, 2, 0, 0)}}),
               std::invalid_argument);
  // Singular (positive semi-definite) distributions: a single point mass away from the origin,
  // and point masses on one line, have a zero principal moment about their centre of mass, so M
  // is singular. In floating point the cancellation leaves rounding-level pivots of either sign:
  // try many positions so that the test does not pass by luck of the rounding.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d r(u(rng), u(rng), u(rng)), d(u(rng), u(rng), u(rng));
    const double m = 1.0 + std::abs(100.0 * u(rng));
    EXPECT_THROW(MassProperties::from_elements({{"point", m, r, Eigen::Matrix3d::Zero()}}), std::invalid_argument)
        << r.transpose();
    EXPECT_THROW(MassProperties::from_elements({{"a", m, r, Eigen::Matrix3d::Zero()},
                                                {"b", 0.7 * m, r + 1.9 * d, Eigen::Matrix3d::Zero()},
                                                {"c", 0.2 * m, r - 0.4 * d, Eigen::Matrix3d::Zero()}}),
                 std::invalid_argument)
        << r.transpose() << " / " << d.transpose();
  }
  // But three point masses not on one line are a valid (if flat) body, as is a slender one.
  EXPECT_NO_THROW(MassProperties::from_elements({{"a", 1.0, {1, 0, 0}, Eigen::Matrix3d::Zero()},
                                                 {"b", 1.0, {0, 1, 0}, Eigen::Matrix3d::Zero()},
                                                 {"c", 1.0, {0, 0, 1}, Eigen::Matrix3d::Zero()}}));
  EXPECT_NO_THROW(MassProperties::from_elements({{"rod", 50.0, {3, 0, 0}, fdm::inertia_tensor(0.01, 40, 40, 0, 0, 0)}}));
  // A valid single rigid body does not throw.
  EXPECT_NO_THROW(MassProperties::from_elements({{"a", 10.0, {1, 2, 3}, Eigen::Matrix3d::Identity()}}));
}

// A box of 8 point masses m at its corners (+-a, +-b, +-c) about its centre has
//   Ixx = 8 m (b^2 + c^2), Iyy = 8 m (a^2 + c^2), Izz = 8 m (a^2 + b^2), no products;
// centred at r0, Steiner moves it to I_c + M (|r0|^2 1 - r0 r0^T), M = 8 m.
TEST(Mass, BoxOfEightCornerMasses) {
  const double m = 12.5, a = 1.5, b = 0.75, c = 0.4;
  const Eigen::Vector3d r0(2.0, -0.5, 0.3);
  std::vector<MassElement> corners;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1})
        corners.push_back({"corner", m, r0 + Eigen::Vector3d(sx * a, sy * b, sz * c), Eigen::Matrix3d::Zero()});
  const MassProperties mp = MassProperties::from_elements(corners);
  const double M = 8.0 * m;
  EXPECT_DOUBLE_EQ(mp.mass_kg, M);
  EXPECT_LE((mp.cm_body_m() - r0).norm(), 1e-14);
  const Eigen::Matrix3d I_c = Eigen::Vector3d(M * (b * b + c * c), M * (a * a + c * c), M * (a * a + b * b)).asDiagonal();
  const Eigen::Matrix3d I_o = I_c + M * (r0.squaredNorm() * Eigen::Matrix3d::Identity() - r0 * r0.transpose());
  // Entries up to ~600 kg m^2: 1e-12 relative to that.
  EXPECT_LE(max_abs(mp.inertia_kgm2 - I_o), 1e-12 * 600);
  // Centred at the origin there are no products of inertia at all.
  std::vector<MassElement> centred;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1})
        centred.push_back({"corner", m, Eigen::Vector3d(sx * a, sy * b, sz * c), Eigen::Matrix3d::Zero()});
  const MassProperties mc = MassProperties::from_elements(centred);
  EXPECT_LE(max_abs(mc.inertia_kgm2 - I_c), 1e-12 * 600);
  EXPECT_LE(mc.first_moment_kgm.norm(), 1e-13);
}

}  // namespace

namespace {

// The 3x3 inverse by the adjugate (the mass properties', once per step while fuel burns) against
// the exact inverse (the same adjugate in long double: 11 more bits, so its own error is 2^-11 of
// the bounds below): random symmetric positive definite matrices over twelve orders of magnitude,
// half of them badly conditioned (a long thin body: one moment down to 1e-6 of the others).
// Each cofactor and the determinant is a difference of products, whose rounding the cancellation
// amplifies by up to cond(A): the forward error is c cond(A) eps with c of order the operations
// on the longest path (two products, a difference, the determinant's three terms, the division:
// about ten; 9.6 was the worst of these 20000). Bound: 16 cond(A) eps. The Cholesky solve that it
// replaced is backward stable and stays within 1 cond(A) eps (0.91 here): the adjugate gives up a
// factor of ten in accuracy on ill-conditioned matrices for a third of the cost. An inertia about
// the centre of mass is well conditioned (the C172's 1.8, the R44's 3.0; a rod thirty times longer
// than thick, (2/3) 30^2 = 600): below cond 1e3, 16 cond eps is under 4e-12 relative.
Eigen::Matrix3d exact_inverse(const Eigen::Matrix3d& A) {
  using L = long double;
  const L a = A(0, 0), b = A(0, 1), c = A(0, 2), d = A(1, 1), e = A(1, 2), f = A(2, 2);
  const L m00 = d * f - e * e, m01 = c * e - b * f, m02 = b * e - c * d;
  const L det = a * m00 + b * m01 + c * m02;
  Eigen::Matrix3d X;
  X << double(m00 / det), double(m01 / det), double(m02 / det), double(m01 / det), double((a * f - c * c) / det),
      double((b * c - a * e) / det), double(m02 / det), double((b * c - a * e) / det), double((a * d - b * b) / det);
  return X;
}

TEST(Mass, TheAdjugateInverseIsAsAccurateAsCholesky) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> entry(-1.0, 1.0), log_scale(-6.0, 6.0), thin(1e-6, 1.0);
  double worst_ours = 0.0, worst_cholesky = 0.0;  // in units of cond(A) eps
  for (int n = 0; n < 20000; ++n) {
    Eigen::Matrix3d B;
    for (int i = 0; i < 9; ++i) B(i) = entry(rng);
    const Eigen::Vector3d moments(1.0, 1.0, n % 2 == 0 ? 1.0 : thin(rng));
    const Eigen::Matrix3d A = std::pow(10.0, log_scale(rng)) * (B * moments.asDiagonal() * B.transpose() +
                                                                1e-9 * Eigen::Matrix3d::Identity());
    const Eigen::LLT<Eigen::Matrix3d> llt(A);
    ASSERT_EQ(llt.info(), Eigen::Success);
    const std::optional<Eigen::Matrix3d> ours = fdm::symmetric_positive_definite_inverse(A);
    ASSERT_TRUE(ours.has_value()) << "matrix " << n << "\n" << A;
    EXPECT_EQ(*ours, ours->transpose());
    const Eigen::Matrix3d exact = exact_inverse(A);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(A, Eigen::EigenvaluesOnly);
    const double unit = eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff() * 0x1p-52 * exact.norm();
    const double ours_error = (*ours - exact).norm() / unit;
    const double cholesky_error = (llt.solve(Eigen::Matrix3d::Identity()) - exact).norm() / unit;
    worst_ours = std::max(worst_ours, ours_error);
    worst_cholesky = std::max(worst_cholesky, cholesky_error);
    ASSERT_LE(ours_error, 16.0) << "matrix " << n << "\n" << A;
    ASSERT_LE(cholesky_error, 1.0) << "matrix " << n << "\n" << A;  // the reference's own check
  }
  std::printf("worst error in cond(A) eps: adjugate %.3f, Cholesky %.3f\n", worst_ours, worst_cholesky);
}

TEST(Mass, TheAdjugateInverseRefusesWhatIsNotPositiveDefinite) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::Matrix3d indefinite, singular, negative, not_a_number;
  indefinite << 1, 2, 0, 2, 1, 0, 0, 0, 1;  // eigenvalues 3, -1, 1: all minors but the second positive
  singular << 1, 1, 0, 1, 1, 0, 0, 0, 1;    // a point mass's kind: det 0
  negative << -1, 0, 0, 0, -1, 0, 0, 0, -1;
  not_a_number << 1, 0, 0, 0, nan, 0, 0, 0, 1;
  for (const Eigen::Matrix3d& A : {indefinite, singular, negative, not_a_number})
    EXPECT_FALSE(fdm::symmetric_positive_definite_inverse(A).has_value()) << A;
  Eigen::Matrix3d third_minor_negative;  // the first two minors positive, the determinant not
  third_minor_negative << 2, 0, 3, 0, 2, 0, 3, 0, 2;
  EXPECT_FALSE(fdm::symmetric_positive_definite_inverse(third_minor_negative).has_value());
}

}  // namespace
