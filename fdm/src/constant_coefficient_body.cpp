#include "fdm/constant_coefficient_body.h"

#include <algorithm>

namespace fdm {

ForcesMoments ConstantCoefficientBody::compute(const FlightConditions& fc) const {
  ForcesMoments out;
  const double qbar_S = fc.dynamic_pressure_Pa * c_.reference_area_m2;
  if (fc.tas_mps > 0.0) out.force_body_N = -qbar_S * c_.drag * fc.vel_air_body_mps / fc.tas_mps;

  // Rate damping, with the rates relative to the air mass or, as the NASA brick model defines
  // its inputs (AIAA S-119 bodyAngularRate), relative to inertial space. They differ by the
  // Earth rate, 7.3e-5 rad/s.
  const double v = std::max(fc.tas_mps, c_.min_airspeed_mps);
  if (v > 0.0) {
    const Eigen::Vector3d& w =
        c_.damping_rates == DampingRates::Inertial ? fc.omega_inertial_body_rps : fc.omega_air_body_rps;
    const double b = c_.span_m, cbar = c_.chord_m;
    out.moment_body_Nm = qbar_S * Eigen::Vector3d(b * c_.roll_damping_per_rad * w.x() * b / (2.0 * v),
                                                  cbar * c_.pitch_damping_per_rad * w.y() * cbar / (2.0 * v),
                                                  b * c_.yaw_damping_per_rad * w.z() * b / (2.0 * v));
  }
  out.moment_body_Nm += c_.reference_point_body_m.cross(out.force_body_N);
  return out;
}

}  // namespace fdm
