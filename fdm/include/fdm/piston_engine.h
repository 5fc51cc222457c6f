#pragma once
// Piston engine, spec 2.8.1 (2.214-2.218, after Allerton [8]). Stateless: the caller owns the engine
// state (running or not, starter engaged) and the engine speed; this class turns them, the pilot's
// levers and the ambient air into manifold pressure, power, shaft torque and fuel flow.
//
// Where we differ from the spec, and why:
//  - (2.214) as printed, MAP = p + (156.9411 throttle - 158.8034) RPM, drops 157 Pa per rpm for each
//    unit of throttle: above 1000 rpm it reaches the closed-throttle pressure by 99 % throttle, so a
//    cruise power setting cannot be held. We keep its full-throttle value (1.86 Pa per rpm below
//    ambient, capped at the engine's maximum) and interpolate linearly with the lever to the engine's
//    minimum manifold pressure at closed throttle (JSBSim's minmp), scaled with the ambient pressure.
//    Linear in the lever at constant rpm; the throttle plate's non-linear flow area is not modelled.
//  - (2.215) as printed, FAR = 0.1 (2 - m^2) rho0/rho, grows from 0.1 at full rich to 0.2 at cut-off:
//    the lever works backwards and cut-off cannot stop the engine. We read it as
//    FAR = 0.1 m (2 - m) rho0/rho = 0.1 (1 - (1 - m)^2) rho0/rho: 0.1 at full rich (as printed),
//    0 at cut-off, monotonic, flat near full rich.
//  - The constants of (2.214), (2.216) and (2.217) are those of Allerton's 2700 rpm engine. For another
//    rated speed the engine speed is scaled by 2700 / rated rpm (identical for the IO-320).
//  - The spec leaves the power factor F_p(FAR) to [8]; see power_factor().
//  - (2.215)'s 0.1 at full rich, sea level, is a parameter (full_rich_fuel_air_ratio, default 0.1):
//    a carburettor's full-rich setting is the maker's. At 0.1 the engine runs 30 % rich of best power
//    and loses 5-10 % of its power (JSBSim's mixture-efficiency table gives 0.93 there), which the
//    handbook's full-rich climb figures do not show.
// Checked for dimensions: (2.214) Pa + Pa/rpm * rpm; (2.216) W * Pa * (1/(Pa rpm) * rpm); (2.217)
// W * (1/rpm) * rpm^2/rpm. All consistent; with F_p = 1 they give P_N = 0.997 P_max at 2700 rpm,
// full throttle, sea level ISA. Note that the friction (2.217) is then 41 % of the static power: power
// falls with altitude faster than the density (about 0.45 P_max at 3000 m, where Gagg and Ferrar's
// 1.132 sigma - 0.132 gives 0.71).
#include "fdm/atmosphere.h"

namespace fdm {

enum class Magnetos { Off, Left, Right, Both };

struct PistonEngineParameters {
  double max_power_W = 0.0;               // P_max of (2.216), (2.217)
  double rated_omega_rad_s = 0.0;         // engine speed of P_max; (2.214)-(2.217) are written for 2700 rpm
  double min_manifold_pressure_Pa = 0.0;  // MAP clamp, e.g. 10 inHg for the IO-320
  double max_manifold_pressure_Pa = 0.0;  // e.g. 28.5 inHg
  double full_rich_fuel_air_ratio = 0.1;  // FAR at full rich, sea-level density: (2.215)'s 0.1 unless the file says
  double bsfc_kg_per_J = 0.0;             // brake specific fuel consumption at the best-power mixture
                                          // (JSBSim's <bsfc> is read by FGPiston as an indicated SFC)
  double single_magneto_loss = 0.0;       // fraction of the combustion power lost on one magneto
  double starter_stall_torque_Nm = 0.0;   // starter: torque falling linearly from stall ...
  double starter_free_omega_rad_s = 0.0;  // ... to zero at this engine speed
};

struct PistonEngineInputs {
  double throttle = 0.0;  // 0 .. 1
  double mixture = 1.0;   // 0 (cut-off) .. 1 (full rich)
  Magnetos magnetos = Magnetos::Both;
  bool running = false;   // combustion takes place (decided by the caller's start/stop logic)
  bool starter = false;   // starter motor engaged
};

struct PistonEngineOutput {
  double manifold_pressure_Pa = 0.0;
  double fuel_air_ratio = 0.0;
  double power_factor = 0.0;     // F_p(FAR)
  double net_power_W = 0.0;      // P_N (2.218), or minus the friction if not running; without the starter
  double shaft_torque_Nm = 0.0;  // net power / omega plus the starter torque
  double fuel_flow_kg_s = 0.0;
};

class PistonEngine {
 public:
  // Best-power fuel-air ratio and the lean and rich limits of combustion: the ends of JSBSim's
  // Mixture_Efficiency_Correlation (FGPiston.cpp), whose plateau starts at 0.0779.
  static constexpr double kBestPowerFar = 0.078;
  static constexpr double kLeanLimitFar = 0.050;
  static constexpr double kRichLimitFar = 0.125;
  static constexpr double kSpecRatedRpm = 2700.0;  // the engine of (2.214)-(2.217)
  static constexpr double kSpecFullRichFar = 0.1;  // (2.215) at full rich and sea-level density

  explicit PistonEngine(const PistonEngineParameters& p);  // throws std::invalid_argument

  const PistonEngineParameters& parameters() const { return p_; }

  /// The engine at speed omega (rad/s, crankshaft) in the ambient air.
  PistonEngineOutput evaluate(const PistonEngineInputs& in, double omega_rad_s, const AtmosphereState& air) const;

  /// (2.214), clamped to [min, max] MAP.
  double manifold_pressure_Pa(double throttle, double omega_rad_s, double ambient_pressure_Pa) const;
  /// (2.215), with the lever direction corrected (see above), for a full-rich FAR (spec: 0.1).
  static double fuel_air_ratio(double mixture, double density_kg_m3, double full_rich_far = kSpecFullRichFar);
  /// The mixture lever setting that gives the best-power FAR at this density (1 if even full rich is leaner).
  static double best_power_mixture(double density_kg_m3, double full_rich_far = kSpecFullRichFar);
  /// The same two for this engine's carburettor.
  double fuel_air_ratio_of(double mixture, double density_kg_m3) const {
    return fuel_air_ratio(mixture, density_kg_m3, p_.full_rich_fuel_air_ratio);
  }
  double best_power_mixture_of(double density_kg_m3) const {
    return best_power_mixture(density_kg_m3, p_.full_rich_fuel_air_ratio);
  }
  /// Whether this mixture burns at all in this air (between the lean and rich limits).
  bool burns(double mixture, double density_kg_m3) const {
    return power_factor(fuel_air_ratio_of(mixture, density_kg_m3)) > 0.0;
  }
  /// F_p: 1 at kBestPowerFar, 0 at and beyond the lean and rich limits.
  static double power_factor(double fuel_air_ratio);

 private:
  PistonEngineParameters p_;
};

}  // namespace fdm
