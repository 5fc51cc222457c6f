#pragma once
// Mass and inertia (spec 2.7): structural groups with their own inertia, point masses for the
// variable masses, summed about the body-axis origin with Steiner's theorem (2.210).
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace fdm {

/// A rigid part of the vehicle: its mass, its centre of mass in body axes and its inertia tensor
/// about its own centre of mass in body-parallel axes (zero for a point mass).
struct MassElement {
  std::string name;
  double mass_kg = 0.0;
  Eigen::Vector3d cm_body_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_cm_kgm2 = Eigen::Matrix3d::Zero();
};

/// Inertia tensor from its moments and products, with the sign convention of (2.20):
/// off-diagonal terms are -Ixy, -Ixz, -Iyz.
Eigen::Matrix3d inertia_tensor(double ixx, double iyy, double izz, double ixy, double ixz, double iyz);

/// Steiner's theorem (2.210): the inertia of an element about the body origin.
Eigen::Matrix3d inertia_about_origin(const MassElement& e);

/// The inverse of a symmetric 3x3 matrix (only its upper triangle is read) if it is positive
/// definite, else none. Exactly symmetric.
std::optional<Eigen::Matrix3d> symmetric_positive_definite_inverse(const Eigen::Matrix3d& A);

/// What the equations of motion need of the mass distribution, about the body-axis origin.
struct MassProperties {
  double mass_kg = 0.0;
  Eigen::Vector3d first_moment_kgm = Eigen::Vector3d::Zero();  // S_b, (2.212)
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();       // I_b about the origin, (2.211)
  Eigen::Matrix<double, 6, 6> generalized_mass_inverse = Eigen::Matrix<double, 6, 6>::Zero();  // M^-1, (2.24)

  Eigen::Vector3d cm_body_m() const { return first_moment_kgm / mass_kg; }  // (2.213)

  /// Sums the elements (2.211, 2.212) and inverts the generalized mass matrix (2.24) once, so that
  /// each derivative evaluation only multiplies (2.25). Throws std::invalid_argument if the total
  /// mass is not positive or the inertia is not positive definite.
  static MassProperties from_elements(const std::vector<MassElement>& elements);
  /// The same from the sums themselves (mass, first moment and inertia about the origin). No
  /// allocation: the FDM calls it once per step while fuel burns.
  static MassProperties from_sums(double mass_kg, const Eigen::Vector3d& first_moment_kgm,
                                  const Eigen::Matrix3d& inertia_kgm2);
  /// The same without the positive-definiteness check, for a distribution known to be physical
  /// (a checked one with non-negative point masses added: fuel). Throws only if the inverse fails.
  static MassProperties from_sums_unchecked(double mass_kg, const Eigen::Vector3d& first_moment_kgm,
                                            const Eigen::Matrix3d& inertia_kgm2);
};

/// The running sums (2.210)-(2.212) over mass elements and point masses.
struct MassSums {
  double mass_kg = 0.0;
  Eigen::Vector3d first_moment_kgm = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();  // about the body origin
  void add(const MassElement& e);
  void add_point_mass(double mass_kg, const Eigen::Vector3d& cm_body_m);
  /// The same with [r]x^2 = skew(r) * skew(r) already worked out (a fuel tank's, once per step).
  void add_point_mass(double mass_kg, const Eigen::Vector3d& cm_body_m, const Eigen::Matrix3d& skew_r_squared);
  MassProperties properties() const { return MassProperties::from_sums(mass_kg, first_moment_kgm, inertia_kgm2); }
  MassProperties properties_unchecked() const {
    return MassProperties::from_sums_unchecked(mass_kg, first_moment_kgm, inertia_kgm2);
  }
};

/// The generalized mass matrix M of spec (2.24).
Eigen::Matrix<double, 6, 6> generalized_mass_matrix(double mass_kg, const Eigen::Vector3d& first_moment_kgm,
                                                    const Eigen::Matrix3d& inertia_kgm2);

}  // namespace fdm
