#pragma once
// The fuselage (spec 2.5.2): the tail-off model for the whole body at once, for components whose
// asymmetric effects are negligible (a helicopter's fuselage, the C172's body if the wing is
// modelled apart). C_L, C_D, C_m of alpha and C_Y, C_l, C_n of beta [rad] of the flow at its
// reference point (2.50), forces and moments by (2.53)-(2.60); signs in aero_surface.h.
#include <Eigen/Core>

#include "fdm/aero_surface.h"
#include "fdm/force_model.h"

namespace fdm {

struct FuselageData {
  Eigen::Vector3d reference_point_body_m = Eigen::Vector3d::Zero();  // where the coefficients act
  double area_m2 = 0.0;    // reference area
  double length_m = 0.0;   // reference length of the moment coefficients
  AngleTables tables;
};

class Fuselage final : public ForceModel {
 public:
  explicit Fuselage(FuselageData d);  // throws std::invalid_argument for a negative area or length
  ForcesMoments compute(const FlightConditions& c) const override;
  const FuselageData& data() const { return d_; }

 private:
  FuselageData d_;
  AngleTables::SharedSearches shared_;  // of d_.tables
};

}  // namespace fdm
