#pragma once
// One half of the tail-off aircraft (spec 2.5.1, 2.50-2.60): a left and a right HalfWing make the
// wing-body, and give roll damping, adverse yaw and asymmetric stall from the local flow at each
// half's aerodynamic centre. Coefficient signs and axes: see aero_surface.h.
//
//   C_L = C_L(alpha) + dC_L,flap(delta_f) + dC_L/d delta_a * delta_a,local
//   C_D = C_D(alpha) + dC_D,flap(delta_f) + dC_D/d delta_a * delta_a,local
//   C_m = C_m(alpha) + dC_m,flap(delta_f),   C_Y, C_l, C_n of beta,
// alpha and beta those of this half's local flow (2.50). The flap deflection is
// delta_f = Controls::flaps * max; the aileron deflection of this half, positive trailing edge
// down, is delta_a,local = -/+ Controls::roll * max on the right/left half: right stick lowers
// the left aileron and raises the right one (roll right). A positive dC_D/d delta_a gives the
// down-going aileron's half more drag: adverse yaw, as JSBSim's C_n,delta_a.
// All three moment coefficients use the mean chord as reference length (2.56-2.58).
//
// Ground effect (optional; the spec has none, this follows JSBSim's c172p and McCormick,
// "Aerodynamics, Aeronautics and Flight Mechanics", 2nd ed., sec. 4.9): near the ground the
// wing's trailing vortices are weakened by their images, so the lift at a given alpha rises and
// the induced drag falls. With h the height of this half's aerodynamic centre above the terrain
// and b the span, k_L(h/b) multiplies the lift of alpha and flaps, and k_D(h/b) the drag of
// alpha and flaps above the zero-lift drag C_D0 (which the ground does not change):
//   C_L = k_L (C_L(alpha) + dC_L,flap) + dC_L,aileron
//   C_D = C_D0 + k_D (C_D(alpha) - C_D0 + dC_D,flap) + dC_D,aileron
// Not modelled: stall hysteresis.
#include <span>

#include <Eigen/Core>

#include "fdm/aero_surface.h"
#include "fdm/force_model.h"
#include "fdm/ground_plane.h"

namespace fdm {

enum class WingSide { Left, Right };

struct HalfWingData {
  WingSide side = WingSide::Right;
  Eigen::Vector3d aerodynamic_centre_body_m = Eigen::Vector3d::Zero();  // r_AC
  double area_m2 = 0.0;   // S of this half (half the wing area)
  double chord_m = 0.0;   // mean aerodynamic chord
  AngleTables tables;
  double max_flap_rad = 0.0;
  Coefficient flap_lift, flap_drag, flap_pitch;  // increments, of the flap deflection [rad]
  ControlSurface aileron_lift;  // dC_L/d delta_a [1/rad] and the maximum aileron deflection
  double aileron_drag_per_rad = 0.0;  // dC_D/d delta_a [1/rad]
  struct GroundEffect {
    Coefficient lift_factor, drag_factor;  // k_L, k_D of h/b; empty: no ground effect
    double span_m = 0.0;                   // b, of the whole wing
    double zero_lift_drag = 0.0;           // C_D0, the part of C_D(alpha) the ground leaves alone
  } ground_effect;
};

/// The factors k_L and k_D at height h above the ground (1 and 1 out of ground effect).
struct GroundEffectFactors {
  double lift = 1.0, drag = 1.0;
};

class HalfWing final : public ForceModel {
 public:
  explicit HalfWing(HalfWingData d);  // throws std::invalid_argument for a negative area or chord
  ForcesMoments compute(const FlightConditions& c) const override;  // the terrain asked now
  /// Discrete states: the ground's plane under the aerodynamic centre, taken at the step's start
  /// within the ground effect's reach (ground_plane.h), for the ground effect's height.
  std::size_t discrete_state_count() const override { return kGroundPlaneSize; }
  ForcesMoments compute_with_state(const FlightConditions& c, std::span<const double> continuous,
                                   std::span<const double> discrete, std::span<double> continuous_dot) const override;
  void update(const FlightConditions& c, std::span<const double> continuous, std::span<double> discrete,
              double dt_s) const override;
  double flap_travel_rad() const override { return d_.max_flap_rad; }
  void add_deflections(const Controls& positions, SurfaceDeflections& d) const override;

  /// This half's aileron deflection [rad], positive trailing edge down.
  double aileron_deflection_rad(const Controls& controls) const;
  /// The coefficients at the local flow angles `local` with the pilot's inputs, in or out of
  /// ground effect.
  Coefficients coefficients(const AeroAngles& local, const Controls& controls, GroundEffectFactors ge = {}) const;
  /// k_L and k_D with the aerodynamic centre `height_m` above the ground.
  GroundEffectFactors ground_effect(double height_m) const;
  const HalfWingData& data() const { return d_; }

 private:
  /// The height of the aerodynamic centre above the terrain under it (+inf without a terrain or
  /// beyond the ground effect's reach): the kept plane's, or the terrain asked when none is kept.
  double height_above_ground_m(const FlightConditions& c, std::span<const double> kept) const;
  bool beyond_ground_effect(const FlightConditions& c) const;
  HalfWingData d_;
  // Per-wing constants of height_above_ground_m's early exit, computed once at construction.
  double centre_distance_m_ = 0.0;    // |r_AC|
  double ground_effect_reach_m_ = 0.0;  // the height above which the factors hold their end values
  GroundEffectFactors far_factors_;     // ground_effect(+inf): out of reach, the tables' end values
  AngleTables::SharedSearches shared_;  // of d_.tables
  bool flaps_one_search_ = false;       // the three flap tables share their breakpoints
  bool ground_effect_one_search_ = false;  // so do the ground effect's two factors
};

}  // namespace fdm
