#include "fdm/piston_engine.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fdm {
namespace {
// (2.216): static power per P_max and per pascal of MAP is a_rpm * RPM - b.
constexpr double kStaticA = 7.198759595625e-9;  // 1/(Pa rpm)
constexpr double kStaticB = 1.84583579375e-6;   // 1/Pa
constexpr double kFriction = 2.58125e-4;        // (2.217), 1/rpm
}  // namespace

PistonEngine::PistonEngine(const PistonEngineParameters& p) : p_(p) {
  if (!(p_.max_power_W > 0.0)) throw std::invalid_argument("piston engine: maximum power must be positive");
  if (!(p_.rated_omega_rad_s > 0.0)) throw std::invalid_argument("piston engine: rated speed must be positive");
  if (!(p_.min_manifold_pressure_Pa > 0.0) || !(p_.max_manifold_pressure_Pa >= p_.min_manifold_pressure_Pa))
    throw std::invalid_argument("piston engine: manifold pressure limits must satisfy 0 < min <= max");
  if (!(p_.full_rich_fuel_air_ratio > kLeanLimitFar && p_.full_rich_fuel_air_ratio < 1.0))
    throw std::invalid_argument("piston engine: the full-rich fuel-air ratio must be above the lean limit 0.05 and below 1");
  if (!(p_.bsfc_kg_per_J >= 0.0)) throw std::invalid_argument("piston engine: BSFC must not be negative");
  if (!(p_.single_magneto_loss >= 0.0 && p_.single_magneto_loss <= 1.0))
    throw std::invalid_argument("piston engine: single-magneto loss must be between 0 and 1");
  if (!(p_.starter_stall_torque_Nm >= 0.0) || !(p_.starter_free_omega_rad_s >= 0.0))
    throw std::invalid_argument("piston engine: starter torque and speed must not be negative");
}

double PistonEngine::manifold_pressure_Pa(double throttle, double omega_rad_s, double ambient_pressure_Pa) const {
  const double rpm = std::abs(omega_rad_s) / p_.rated_omega_rad_s * kSpecRatedRpm;  // scaled, as in evaluate()
  // (2.214) at full throttle: a drop of 1.86 Pa per rpm below ambient; std::clamp would pass a NaN
  // through, fmax/fmin do not.
  const double full = std::fmin(ambient_pressure_Pa + (156.9411 - 158.8034) * rpm, p_.max_manifold_pressure_Pa);
  // Closed throttle: the engine's minimum (idle) manifold pressure, scaled with the ambient pressure
  // (the leak past a closed throttle plate is proportional to the pressure upstream of it).
  const double closed = p_.min_manifold_pressure_Pa * ambient_pressure_Pa / Atmosphere::kSeaLevelPressure_Pa;
  const double throttle_01 = std::fmin(std::fmax(throttle, 0.0), 1.0);
  return std::fmax(closed + (full - closed) * throttle_01, closed);
}

double PistonEngine::fuel_air_ratio(double mixture, double density_kg_m3, double full_rich_far) {
  const double m = std::clamp(mixture, 0.0, 1.0);
  if (!(density_kg_m3 > 0.0)) return 0.0;  // no air: nothing burns (and no division by zero)
  return full_rich_far * m * (2.0 - m) * Atmosphere::kSeaLevelDensity_kg_m3 / density_kg_m3;  // (2.215), corrected
}

double PistonEngine::best_power_mixture(double density_kg_m3, double full_rich_far) {
  // Invert FAR_rich (1 - (1 - m)^2) rho0/rho = FAR_best.
  const double x = kBestPowerFar / (full_rich_far * Atmosphere::kSeaLevelDensity_kg_m3) * density_kg_m3;
  if (!(x < 1.0)) return 1.0;
  return 1.0 - std::sqrt(1.0 - std::max(x, 0.0));
}

double PistonEngine::power_factor(double far) {
  // Engineering estimate: F_p = 1 - s^4, s the distance from best power scaled by the distance to the
  // limit on that side. Flat-topped like JSBSim's Mixture_Efficiency_Correlation (within 0.1 of it
  // except within 0.002 of the lean and 0.01 of the rich limit, where the table falls off more steeply);
  // 0.97 at the stoichiometric, about peak-EGT, 0.0667. C1 at the peak, zero outside the limits.
  if (!(far > kLeanLimitFar && far < kRichLimitFar)) return 0.0;
  const double s = far < kBestPowerFar ? (kBestPowerFar - far) / (kBestPowerFar - kLeanLimitFar)
                                       : (far - kBestPowerFar) / (kRichLimitFar - kBestPowerFar);
  const double s2 = s * s;
  return 1.0 - s2 * s2;
}

PistonEngineOutput PistonEngine::evaluate(const PistonEngineInputs& in, double omega_rad_s,
                                          const AtmosphereState& air) const {
  PistonEngineOutput out;
  const double omega = std::isfinite(omega_rad_s) ? omega_rad_s : 0.0;
  // The spec's RPM, scaled to its 2700 rpm engine; signed, so that friction opposes any rotation.
  const double rpm = omega / p_.rated_omega_rad_s * kSpecRatedRpm;
  const double rpm_abs = std::abs(rpm);

  out.manifold_pressure_Pa = manifold_pressure_Pa(in.throttle, omega, air.pressure_Pa);
  out.fuel_air_ratio = fuel_air_ratio_of(in.mixture, air.density_kg_m3);
  out.power_factor = power_factor(out.fuel_air_ratio);

  // (2.216). It is negative below b/a = 256 rpm, where the model no longer describes a firing
  // engine: no combustion power there. This also keeps P_S / omega bounded as omega -> 0.
  const double static_W = p_.max_power_W * out.manifold_pressure_Pa * std::max(kStaticA * rpm_abs - kStaticB, 0.0);
  // (2.217). Its torque dP / omega = P_max k RPM / omega_rated is linear in the speed: no singularity at
  // rest, and signed so that it opposes rotation either way.
  const double friction_W = p_.max_power_W * kFriction * rpm * rpm / kSpecRatedRpm;
  const double friction_torque_Nm = -p_.max_power_W * kFriction * rpm / p_.rated_omega_rad_s;

  double combustion_torque_Nm = 0.0;
  const bool firing = in.running && in.magnetos != Magnetos::Off && omega > 0.0;
  if (firing) {
    // One magneto: slower burn from a single spark plug per cylinder. JSBSim applies its sparkfaildrop
    // to the indicated power in the same way (FGPiston::doEnginePower).
    const double spark = in.magnetos == Magnetos::Both ? 1.0 : 1.0 - p_.single_magneto_loss;
    const double combustion_W = static_W * out.power_factor * spark;
    combustion_torque_Nm = combustion_W / omega;
    out.net_power_W = combustion_W - friction_W;  // (2.218)
    // Fuel flows with the air, whatever the spark: the brake power this air flow would give at the
    // best-power mixture, times the BSFC there, scaled by how much richer or leaner than best power we are.
    const double best_power_W = std::max(static_W - friction_W, 0.0);
    out.fuel_flow_kg_s = p_.bsfc_kg_per_J * best_power_W * out.fuel_air_ratio / kBestPowerFar;
  } else {
    out.net_power_W = -friction_W;
  }

  double starter_torque_Nm = 0.0;
  if (in.starter && p_.starter_free_omega_rad_s > 0.0)
    starter_torque_Nm = p_.starter_stall_torque_Nm * std::clamp(1.0 - omega / p_.starter_free_omega_rad_s, 0.0, 1.0);

  out.shaft_torque_Nm = combustion_torque_Nm + friction_torque_Nm + starter_torque_Nm;
  return out;
}

}  // namespace fdm
