#include "fdm/half_wing.h"

namespace fdm {

HalfWing::HalfWing(HalfWingData d) : d_(std::move(d)) {
  require_non_negative(d_.area_m2, "half-wing area");
  require_non_negative(d_.chord_m, "half-wing chord");
}

double HalfWing::aileron_deflection_rad(const Controls& controls) const {
  // Right stick: the left aileron goes down (positive), the right one up; each within its travel.
  return d_.aileron_lift.deflection_rad(d_.side == WingSide::Left ? controls.roll : -controls.roll);
}

Coefficients HalfWing::coefficients(const AeroAngles& local, const Controls& controls) const {
  Coefficients k = d_.tables(local);
  const double flap = controls.flaps * d_.max_flap_rad;
  const double aileron = aileron_deflection_rad(controls);
  k.lift += d_.flap_lift(flap) + d_.aileron_lift.increment(aileron);
  k.drag += d_.flap_drag(flap) + d_.aileron_drag_per_rad * aileron;
  k.pitch += d_.flap_pitch(flap);
  return k;
}

ForcesMoments HalfWing::compute(const FlightConditions& c) const {
  const LocalFlow flow = local_flow(c, d_.aerodynamic_centre_body_m);
  return surface_forces(flow, coefficients(flow.angles, c.controls), d_.area_m2, d_.chord_m,
                        d_.aerodynamic_centre_body_m);
}

}  // namespace fdm
