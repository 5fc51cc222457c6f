#include "fdm/aero_surface.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fdm {

LocalFlow local_flow(const FlightConditions& c, const Eigen::Vector3d& r_body_m) {
  LocalFlow f;
  f.vel_body_mps = c.vel_air_body_mps + c.omega_air_body_rps.cross(r_body_m);  // (2.50)
  f.speed_mps = f.vel_body_mps.norm();
  f.dynamic_pressure_Pa = 0.5 * c.air.density_kg_m3 * f.speed_mps * f.speed_mps;
  f.angles = aero_angles(f.vel_body_mps);
  return f;
}

Coefficients AngleTables::operator()(const AeroAngles& a) const {
  Coefficients k;
  k.lift = lift(a.alpha_rad);
  k.drag = drag(a.alpha_rad);
  k.pitch = pitch(a.alpha_rad);
  k.side = side_force(a.beta_rad);
  k.roll = roll(a.beta_rad);
  k.yaw = yaw(a.beta_rad);
  return k;
}

ForcesMoments surface_forces(const LocalFlow& flow, const Coefficients& k, double area_m2, double length_m,
                             const Eigen::Vector3d& r_body_m) {
  ForcesMoments out;
  const double qS = flow.dynamic_pressure_Pa * area_m2;
  if (!(qS > 0.0)) return out;  // at rest: nothing, and no 0 * inf from the tables
  const double alpha = flow.angles.alpha_rad, beta = flow.angles.beta_rad;
  const Eigen::Vector3d F_a = qS * Eigen::Vector3d(k.drag, k.side, k.lift);                 // (2.53)-(2.55)
  const Eigen::Vector3d M_s = qS * length_m * Eigen::Vector3d(-k.roll, k.pitch, -k.yaw);  // (2.56)-(2.58)
  out.force_body_N = dcm_body_from_aero(alpha, beta) * F_a;                                  // (2.59)
  out.moment_body_Nm = dcm_body_from_stability(alpha) * M_s + r_body_m.cross(out.force_body_N);  // (2.60)
  return out;
}

void require_non_negative(double value, const char* what) {
  if (!(value >= 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string(what) + " must be a finite number, not negative");
}

}  // namespace fdm
