#include "fdm/aero_surface.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fdm {

LocalFlow local_flow(const FlightConditions& c, const Eigen::Vector3d& r_body_m) {
  LocalFlow f;
  f.vel_body_mps = c.vel_air_body_mps + c.omega_air_body_rps.cross(r_body_m);  // (2.50)
  f.speed_mps = f.vel_body_mps.norm();
  f.dynamic_pressure_Pa = 0.5 * c.air.density_kg_m3 * f.speed_mps * f.speed_mps;
  const double u = f.vel_body_mps.x(), v = f.vel_body_mps.y(), w = f.vel_body_mps.z();
  const double v_xz = std::sqrt(u * u + w * w);
  if (v_xz > 0.0) {
    f.sin_alpha = w / v_xz;
    f.cos_alpha = u / v_xz;
  }
  if (f.speed_mps > 0.0) {
    f.sin_beta = std::clamp(v / f.speed_mps, -1.0, 1.0);  // as aero_angles' asin
    f.cos_beta = v_xz / f.speed_mps;
  }
  return f;
}

// As aero_angles(vel_body_mps), with its speed already computed.
double LocalFlow::alpha_rad() const { return speed_mps <= 0.0 ? 0.0 : std::atan2(vel_body_mps.z(), vel_body_mps.x()); }
double LocalFlow::beta_rad() const {
  return speed_mps <= 0.0 ? 0.0 : std::asin(std::clamp(vel_body_mps.y() / speed_mps, -1.0, 1.0));
}

AeroAngles AngleTables::angles_read(const LocalFlow& flow) const {
  AeroAngles a;
  if (!lift.empty() || !drag.empty() || !pitch.empty()) a.alpha_rad = flow.alpha_rad();
  if (!side_force.empty() || !roll.empty() || !yaw.empty()) a.beta_rad = flow.beta_rad();
  return a;
}

Coefficients AngleTables::operator()(const AeroAngles& a, SharedSearches shared) const {
  Coefficients k;
  const auto of_alpha = CoefficientTriple{lift, drag, pitch}(a.alpha_rad, shared.alpha);
  const auto of_beta = CoefficientTriple{side_force, roll, yaw}(a.beta_rad, shared.beta);
  k.lift = of_alpha.a;
  k.drag = of_alpha.b;
  k.pitch = of_alpha.c;
  k.side = of_beta.a;
  k.roll = of_beta.b;
  k.yaw = of_beta.c;
  return k;
}

ForcesMoments surface_forces(const LocalFlow& flow, const Coefficients& k, double area_m2, double length_m,
                             const Eigen::Vector3d& r_body_m) {
  ForcesMoments out;
  const double qS = flow.dynamic_pressure_Pa * area_m2;
  if (!(qS > 0.0)) return out;  // at rest: nothing, and no 0 * inf from the tables
  const double sa = flow.sin_alpha, ca = flow.cos_alpha, sb = flow.sin_beta, cb = flow.cos_beta;
  const Eigen::Vector3d F_a = qS * Eigen::Vector3d(k.drag, k.side, k.lift);                 // (2.53)-(2.55)
  const Eigen::Vector3d M_s = qS * length_m * Eigen::Vector3d(-k.roll, k.pitch, -k.yaw);  // (2.56)-(2.58)
  // (2.59) and (2.60) with the matrices (2.47) and (2.45) written out, see rotations.h.
  const double fx = -ca * cb * F_a.x() - ca * sb * F_a.y() + sa * F_a.z();
  const double fy = -sb * F_a.x() + cb * F_a.y();
  const double fz = -sa * cb * F_a.x() - sa * sb * F_a.y() - ca * F_a.z();
  out.force_body_N = Eigen::Vector3d(fx, fy, fz);
  // M_b + r x F (2.62), the cross product written out as Eigen's is: through Eigen's, a temporary
  // on the stack stored as three doubles and loaded back as a pair, which the store buffer
  // cannot forward (a third of this function's time in `perf annotate`).
  const double rx = r_body_m.x(), ry = r_body_m.y(), rz = r_body_m.z();
  out.moment_body_Nm = Eigen::Vector3d((-ca * M_s.x() + sa * M_s.z()) + (ry * fz - rz * fy),
                                       M_s.y() + (rz * fx - rx * fz),
                                       (-sa * M_s.x() - ca * M_s.z()) + (rx * fy - ry * fx));
  return out;
}

void require_non_negative(double value, const char* what) {
  if (!(value >= 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string(what) + " must be a finite number, not negative");
}

}  // namespace fdm
