#pragma once
// A body with constant aerodynamic coefficients: drag along the relative wind and linear rate
// damping. Enough for the NASA check-case sphere and brick (brick_aero.dml):
//   D = qbar S C_D,  L = qbar S b C_lp p b / (2V),  M = qbar S c C_mq q c / (2V),
//   N = qbar S b C_nr r b / (2V),  with V = max(TAS, V_min) so the damping stays finite at rest.
#include <Eigen/Core>

#include "fdm/force_model.h"

namespace fdm {

/// Which angular velocity the damping derivatives multiply.
enum class DampingRates { Air, Inertial };

struct ConstantCoefficients {
  double reference_area_m2 = 0.0;
  double span_m = 0.0;
  double chord_m = 0.0;
  double drag = 0.0;                 // C_D
  double roll_damping_per_rad = 0.0;   // C_lp
  double pitch_damping_per_rad = 0.0;  // C_mq
  double yaw_damping_per_rad = 0.0;    // C_nr
  double min_airspeed_mps = 0.0;       // floor of V in the damping terms
  DampingRates damping_rates = DampingRates::Air;
  Eigen::Vector3d reference_point_body_m = Eigen::Vector3d::Zero();  // where the forces act
};

class ConstantCoefficientBody final : public ForceModel {
 public:
  explicit ConstantCoefficientBody(const ConstantCoefficients& c) : c_(c) {}
  ForcesMoments compute(const FlightConditions& c) const override;
  const ConstantCoefficients& coefficients() const { return c_; }

 private:
  ConstantCoefficients c_;
};

}  // namespace fdm
