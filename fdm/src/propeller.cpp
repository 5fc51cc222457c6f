#include "fdm/propeller.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace fdm {

FixedPitchPropeller::FixedPitchPropeller(double diameter_m, Table1D thrust_coefficient_of_J,
                                         Table1D power_coefficient_of_J, std::optional<Table1D> thrust_factor_of_tip_mach,
                                         std::optional<Table1D> power_factor_of_tip_mach)
    : diameter_m_(diameter_m),
      ct_(std::move(thrust_coefficient_of_J)),
      cp_(std::move(power_coefficient_of_J)),
      ct_mach_(std::move(thrust_factor_of_tip_mach)),
      cp_mach_(std::move(power_factor_of_tip_mach)) {
  if (!(diameter_m_ > 0.0) || !std::isfinite(diameter_m_))
    throw std::invalid_argument("propeller: diameter must be a positive number");
}

PropellerOutput FixedPitchPropeller::evaluate(double omega_rad_s, double axial_airspeed_mps,
                                              const AtmosphereState& air) const {
  PropellerOutput out;
  const double n_rps = omega_rad_s / (2.0 * std::numbers::pi);  // the spec's n, rev/s
  if (!(n_rps > 0.0) || !std::isfinite(n_rps) || !std::isfinite(axial_airspeed_mps)) return out;

  const double d = diameter_m_;
  out.advance_ratio = axial_airspeed_mps / (n_rps * d);  // (2.221)
  // Speeds of hundreds of m/s: their squares cannot overflow, so the plain root, not hypot (glibc's
  // guards against that at several times the cost).
  const double rotational_mps = std::numbers::pi * n_rps * d;
  const double tip_speed_mps = std::sqrt(rotational_mps * rotational_mps + axial_airspeed_mps * axial_airspeed_mps);
  out.tip_mach = air.speed_of_sound_mps > 0.0 ? tip_speed_mps / air.speed_of_sound_mps : 0.0;

  double ct = ct_(out.advance_ratio);
  double cp = cp_(out.advance_ratio);
  if (ct_mach_) ct *= (*ct_mach_)(out.tip_mach);
  if (cp_mach_) cp *= (*cp_mach_)(out.tip_mach);

  const double rho_n2 = air.density_kg_m3 * n_rps * n_rps;
  const double d4 = d * d * d * d;
  out.thrust_N = rho_n2 * d4 * ct;                    // (2.219)
  out.power_W = rho_n2 * n_rps * d4 * d * cp;         // (2.220)
  // (2.222) with (2.220) substituted: Q = rho n^2 D^5 C_P / (2 pi), no division by n.
  out.torque_Nm = rho_n2 * d4 * d * cp / (2.0 * std::numbers::pi);
  return out;
}

}  // namespace fdm
