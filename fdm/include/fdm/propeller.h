#pragma once
// Fixed-pitch propeller, spec 2.8.2: thrust (2.219), power (2.220) and torque (2.222) from the thrust
// and power coefficients tabulated against the advance ratio J = V / (n D) (2.221), n in rev/s.
// Optional multipliers on C_T and C_P against the helical tip Mach number sqrt((pi n D)^2 + V^2) / a,
// as in JSBSim's CT_MACH and CP_MACH tables; without them the factors are 1.
//
// Beyond the tables: J, and the tip Mach number, are clamped to the end breakpoints (fdm::Table1D).
// Negative J (flow from behind, e.g. a tailwind on the ground) takes the static J = 0 values. At large J
// (the propeller turning slowly in a fast flow) C_T(J_max) times n^2 makes the thrust go to zero as
// n -> 0 rather than to the drag of a stopped propeller, which scales with V^2 and is not in these
// tables; the JSBSim tables run flat to J = 5 for this reason, well beyond the windmilling J of ~1.2.
// n <= 0 (stopped, or turning backwards) gives no thrust, power or torque.
#include <optional>

#include "fdm/atmosphere.h"
#include "fdm/table.h"

namespace fdm {

struct PropellerOutput {
  double thrust_N = 0.0;       // along the shaft, positive forward
  double power_W = 0.0;        // absorbed from the shaft (negative when windmilling)
  double torque_Nm = 0.0;      // required at the shaft, (2.222)
  double advance_ratio = 0.0;  // J, before clamping to the tables
  double tip_mach = 0.0;       // helical tip Mach number
};

class FixedPitchPropeller {
 public:
  /// throws std::invalid_argument if the diameter is not positive.
  FixedPitchPropeller(double diameter_m, Table1D thrust_coefficient_of_J, Table1D power_coefficient_of_J,
                      std::optional<Table1D> thrust_factor_of_tip_mach = std::nullopt,
                      std::optional<Table1D> power_factor_of_tip_mach = std::nullopt);

  double diameter_m() const { return diameter_m_; }

  /// omega in rad/s; axial airspeed along the shaft, positive into the propeller from the front.
  PropellerOutput evaluate(double omega_rad_s, double axial_airspeed_mps, const AtmosphereState& air) const;

 private:
  double diameter_m_;
  Table1D ct_;
  Table1D cp_;
  std::optional<Table1D> ct_mach_;
  std::optional<Table1D> cp_mach_;
};

}  // namespace fdm
