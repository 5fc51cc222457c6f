#pragma once
// A horizontal or vertical stabilizer (spec 2.5.3) in the local flow at its aerodynamic centre
// (2.50). The horizontal one gives lift and drag, the vertical one side force and drag; their
// moments are only those of the force about the body origin, r_AC x F (2.62). Coefficient signs
// and axes: see aero_surface.h; forces are turned to body axes with the local flow angles (2.59).
//
// Horizontal: alpha_h = alpha + i_h - d eps/d alpha * alpha_wing (2.61), alpha of the local flow,
//   alpha_wing the body's angle of attack at the body origin (FlightConditions::angles(), which
//   stands for the wing's). The spec prints "+ d eps/d alpha alpha"; downwash lowers the tail's
//   angle of attack, so with d eps/d alpha > 0 as usually tabulated it is subtracted (as in MScSim).
//   C_L = C_L(alpha_h) + dC_L/d delta_e delta_e + dC_L/d delta_t delta_t,
//   C_D = C_D(alpha_h) + dC_D/d|delta_e| |delta_e|.
//   Deflections are positive trailing edge down: delta_e = -Controls::pitch * max (stick back
//   raises the elevator, the tail pushes down, the nose goes up), delta_t = -Controls::pitch_trim * max.
// Vertical: C_Y = C_Y(beta) + dC_Y/d delta_r delta_r, C_D = C_D(beta), beta of the local flow;
//   delta_r is positive trailing edge left: delta_r = -Controls::yaw * max (right pedal, nose right).
// The tilt of the tail's lift by the downwash angle is neglected.
#include <Eigen/Core>

#include "fdm/aero_surface.h"
#include "fdm/force_model.h"

namespace fdm {

enum class StabilizerKind { Horizontal, Vertical };

struct StabilizerData {
  StabilizerKind kind = StabilizerKind::Horizontal;
  Eigen::Vector3d aerodynamic_centre_body_m = Eigen::Vector3d::Zero();  // r_AC
  double area_m2 = 0.0;
  // Horizontal only.
  double incidence_rad = 0.0;       // i_h
  double downwash_per_alpha = 0.0;  // d eps / d alpha
  Coefficient lift;                 // C_L(alpha_h)
  ControlSurface elevator;          // dC_L/d delta_e, max deflection
  ControlSurface trim;              // dC_L/d delta_t, max deflection
  double elevator_drag_per_rad = 0.0;  // dC_D/d|delta_e|
  // Vertical only.
  Coefficient side_force;           // C_Y(beta)
  ControlSurface rudder;            // dC_Y/d delta_r, max deflection
  // Both: C_D(alpha_h) (horizontal) or C_D(beta) (vertical).
  Coefficient drag;
};

class Stabilizer final : public ForceModel {
 public:
  explicit Stabilizer(StabilizerData d);  // throws std::invalid_argument for a negative area
  ForcesMoments compute(const FlightConditions& c) const override;
  void add_deflections(const Controls& positions, SurfaceDeflections& d) const override;

  /// alpha_h of (2.61) from the local angle of attack and the wing's.
  double tail_alpha_rad(double local_alpha_rad, double wing_alpha_rad) const;
  /// The coefficients (drag, side force, lift only) in the local flow and the wing's alpha.
  Coefficients coefficients(const AeroAngles& local, double wing_alpha_rad, const Controls& controls) const;
  const StabilizerData& data() const { return d_; }

 private:
  StabilizerData d_;
  bool reads_angle_ = true;  // it has a table of alpha_h (horizontal) or of beta (vertical)
};

}  // namespace fdm
