#include "fdm/stabilizer.h"

#include <cmath>

namespace fdm {

Stabilizer::Stabilizer(StabilizerData d) : d_(std::move(d)) {
  require_non_negative(d_.area_m2, "stabilizer area");
  // A tail whose tables are all absent (the C172's: its elevator alone) never reads its angle.
  reads_angle_ = d_.kind == StabilizerKind::Horizontal ? !d_.lift.empty() || !d_.drag.empty()
                                                        : !d_.side_force.empty() || !d_.drag.empty();
}

double Stabilizer::tail_alpha_rad(double local_alpha_rad, double wing_alpha_rad) const {
  return local_alpha_rad + d_.incidence_rad - d_.downwash_per_alpha * wing_alpha_rad;
}

Coefficients Stabilizer::coefficients(const AeroAngles& local, double wing_alpha_rad, const Controls& controls) const {
  Coefficients k;
  if (d_.kind == StabilizerKind::Horizontal) {
    const double alpha_h = tail_alpha_rad(local.alpha_rad, wing_alpha_rad);
    const double elevator = d_.elevator.deflection_rad(-controls.pitch);
    k.lift = d_.lift(alpha_h) + d_.elevator.increment(elevator) +
             d_.trim.increment(d_.trim.deflection_rad(-controls.pitch_trim));
    k.drag = d_.drag(alpha_h) + d_.elevator_drag_per_rad * std::abs(elevator);
  } else {
    k.side = d_.side_force(local.beta_rad) + d_.rudder.increment(d_.rudder.deflection_rad(-controls.yaw));
    k.drag = d_.drag(local.beta_rad);
  }
  return k;
}

void Stabilizer::add_deflections(const Controls& positions, SurfaceDeflections& d) const {
  if (d_.kind == StabilizerKind::Horizontal) {
    d.elevator_rad = d_.elevator.deflection_rad(-positions.pitch);  // stick back: trailing edge up
    d.pitch_trim_rad = d_.trim.deflection_rad(-positions.pitch_trim);
  } else {
    d.rudder_rad = d_.rudder.deflection_rad(-positions.yaw);  // right pedal: trailing edge right
  }
}

ForcesMoments Stabilizer::compute(const FlightConditions& c) const {
  const LocalFlow flow = local_flow(c, d_.aerodynamic_centre_body_m);
  // The horizontal tail reads only alpha (its own and the wing's, for the downwash), the fin only
  // beta, and neither without a table of it: the angle that is not read is not computed (0 here;
  // an absent table is 0 whatever its argument).
  const bool horizontal = d_.kind == StabilizerKind::Horizontal;
  AeroAngles local;
  double wing_alpha_rad = 0.0;
  if (reads_angle_ && horizontal) {
    local.alpha_rad = flow.alpha_rad();
    wing_alpha_rad = c.alpha_rad();
  } else if (reads_angle_) {
    local.beta_rad = flow.beta_rad();
  }
  const Coefficients k = coefficients(local, wing_alpha_rad, c.controls);
  // No moment coefficients: the moment is r_AC x F alone (2.62).
  return surface_forces(flow, k, d_.area_m2, 0.0, d_.aerodynamic_centre_body_m);
}

}  // namespace fdm
