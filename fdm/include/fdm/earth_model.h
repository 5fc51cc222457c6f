#pragma once
// The planet a scenario flies over: its shape, its rotation and its gravitation.
// Beyond the spec (which treats a flat, non-rotating Earth in its equations of motion): the
// NASA check cases need Earth rotation and J2 gravitation, see Stevens & Lewis [9] sec. 1.6.
#include <string_view>
#include <optional>

#include <Eigen/Core>

#include "fdm/geodesy.h"

namespace fdm {

enum class EarthKind { Wgs84Rotating, Wgs84NonRotating, RoundRotating, RoundNonRotating };

std::optional<EarthKind> parse_earth_kind(std::string_view name);
const char* earth_kind_name(EarthKind kind);

struct EarthModel {
  Ellipsoid ellipsoid = Ellipsoid::wgs84();
  double rotation_rate_rps = 7.292115e-5;  // WGS-84 omega_E
  double gm_m3ps2 = 3.986004418e14;        // WGS-84 GM, including the atmosphere
  double j2 = 1.08262982e-3;               // WGS-84 -sqrt(5) C20 (TR-8350.2); 0 for a round Earth

  /// Round Earth of the NASA check cases 4 and 5: a sphere of the WGS-84 equatorial radius,
  /// point-mass gravitation.
  static EarthModel make(EarthKind kind);

  /// Earth's angular velocity relative to inertial space, in ECEF axes.
  Eigen::Vector3d omega_ecef_rps() const { return {0.0, 0.0, rotation_rate_rps}; }
  /// The same in body axes, T_body_from_ecef omega_ecef: the rotation is about ECEF z, so it is
  /// the rate times the bottom row of T_ecef_from_body (the full product adds only zeros to it).
  Eigen::Vector3d omega_body_rps(const Eigen::Matrix3d& T_ecef_from_body) const {
    return rotation_rate_rps * T_ecef_from_body.row(2).transpose();
  }

  /// Gravitational acceleration (mass attraction only, no centrifugal term) at an ECEF
  /// position: the point mass plus the J2 zonal harmonic (Stevens & Lewis [9] eq. 1.4-15).
  Eigen::Vector3d gravitation_ecef(const Eigen::Vector3d& r_ecef_m) const;
};

}  // namespace fdm
