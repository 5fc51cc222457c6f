#include "fdm/half_wing.h"

#include <algorithm>
#include <limits>

#include "fdm/ground_plane.h"

namespace fdm {

HalfWing::HalfWing(HalfWingData d) : d_(std::move(d)) {
  require_non_negative(d_.area_m2, "half-wing area");
  require_non_negative(d_.chord_m, "half-wing chord");
  // Beyond the tables' last h/b the factors hold their end values.
  const HalfWingData::GroundEffect& g = d_.ground_effect;
  ground_effect_reach_m_ = g.span_m * std::max(g.lift_factor.last_breakpoint(), g.drag_factor.last_breakpoint());
  centre_distance_m_ = d_.aerodynamic_centre_body_m.norm();
  ground_effect_one_search_ = g.lift_factor.same_breakpoints(g.drag_factor);
  far_factors_ = ground_effect(std::numeric_limits<double>::infinity());
  shared_ = d_.tables.shared_searches();
  flaps_one_search_ = CoefficientTriple::shared(d_.flap_lift, d_.flap_drag, d_.flap_pitch);
}

double HalfWing::aileron_deflection_rad(const Controls& controls) const {
  // Right stick: the left aileron goes down (positive), the right one up; each within its travel.
  return d_.aileron_lift.deflection_rad(d_.side == WingSide::Left ? controls.roll : -controls.roll);
}

void HalfWing::add_deflections(const Controls& positions, SurfaceDeflections& d) const {
  (d_.side == WingSide::Left ? d.aileron_left_rad : d.aileron_right_rad) = aileron_deflection_rad(positions);
  d.flap_rad = std::max(d.flap_rad, positions.flaps * d_.max_flap_rad);
}

Coefficients HalfWing::coefficients(const AeroAngles& local, const Controls& controls, GroundEffectFactors ge) const {
  Coefficients k = d_.tables(local, shared_);
  const double flap = controls.flaps * d_.max_flap_rad;
  const double aileron = aileron_deflection_rad(controls);
  const auto flaps = CoefficientTriple{d_.flap_lift, d_.flap_drag, d_.flap_pitch}(flap, flaps_one_search_);
  const double flap_lift = flaps.a, flap_drag = flaps.b;
  const double aileron_lift = d_.aileron_lift.increment(aileron), aileron_drag = d_.aileron_drag_per_rad * aileron;
  if (ge.lift == 1.0 && ge.drag == 1.0) {  // out of ground effect
    k.lift += flap_lift + aileron_lift;
    k.drag += flap_drag + aileron_drag;
  } else {
    const double cd0 = d_.ground_effect.zero_lift_drag;
    k.lift = ge.lift * (k.lift + flap_lift) + aileron_lift;
    k.drag = cd0 + ge.drag * (k.drag - cd0 + flap_drag) + aileron_drag;
  }
  k.pitch += flaps.c;
  return k;
}

GroundEffectFactors HalfWing::ground_effect(double height_m) const {
  const HalfWingData::GroundEffect& g = d_.ground_effect;
  if (g.lift_factor.empty() || !(g.span_m > 0.0)) return {};
  // Below the ground (a wing tip in a crash) the factors stay at their h = 0 values.
  const double h_over_b = std::max(height_m, 0.0) / g.span_m;
  if (ground_effect_one_search_) {  // one search for both: the same cell, so the same numbers
    const Breakpoints::Cell cell = g.lift_factor.locate(h_over_b);
    return {g.lift_factor.at(cell), g.drag_factor.at(cell)};
  }
  return {g.lift_factor(h_over_b), g.drag_factor.empty() ? 1.0 : g.drag_factor(h_over_b)};
}

bool HalfWing::beyond_ground_effect(const FlightConditions& c) const {
  // Above the highest ground by more than the factors' reach (and the centre's distance from the
  // origin) the terrain need not be asked.
  return c.terrain == nullptr ||
         c.position.height_m - centre_distance_m_ - c.terrain->highest_elevation_m() > ground_effect_reach_m_;
}

double HalfWing::height_above_ground_m(const FlightConditions& c, std::span<const double> kept) const {
  if (beyond_ground_effect(c)) return std::numeric_limits<double>::infinity();
  const Eigen::Vector3d& r_body = d_.aerodynamic_centre_body_m;
  if (!ground_plane_kept(kept)) {  // the terrain asked now, as before planes were kept
    const Geodetic ac = geodetic_at_offset(c, c.T_body_from_ned.transpose() * r_body);
    return ac.height_m - c.terrain->at(ac).elevation_m;
  }
  // The plane kept at the step's start (ground_plane.h), turned into body axes as the gear's is
  // (no NED frame to build): the height straight above it, along the local down in body axes
  // (T_body_from_ned's last column), is the height along the normal over the normal's down part.
  const BodyGround g = ground_under_body(c, r_body, kept);
  return g.height_along_normal_m(r_body) / -g.normal_body.dot(c.T_body_from_ned.col(2));
}

ForcesMoments HalfWing::compute_with_state(const FlightConditions& c, std::span<const double>,
                                           std::span<const double> discrete, std::span<double>) const {
  const LocalFlow flow = local_flow(c, d_.aerodynamic_centre_body_m);
  GroundEffectFactors ge;
  if (!d_.ground_effect.lift_factor.empty()) {
    const double h = height_above_ground_m(c, discrete);
    ge = h == std::numeric_limits<double>::infinity() ? far_factors_ : ground_effect(h);
  }
  return surface_forces(flow, coefficients(d_.tables.angles_read(flow), c.controls, ge), d_.area_m2, d_.chord_m,
                        d_.aerodynamic_centre_body_m);
}

ForcesMoments HalfWing::compute(const FlightConditions& c) const { return compute_with_state(c, {}, {}, {}); }

void HalfWing::update(const FlightConditions& c, std::span<const double>, std::span<double> d, double) const {
  // Within the ground effect's reach, the plane under the aerodynamic centre for the next step.
  if (d_.ground_effect.lift_factor.empty() || beyond_ground_effect(c)) {
    if (ground_plane_kept(d)) std::fill(d.begin(), d.end(), 0.0);  // in cruise: none to clear
    return;
  }
  keep_ground_plane(c, c.T_body_from_ned.transpose() * d_.aerodynamic_centre_body_m, d);
}

}  // namespace fdm
