#pragma once
// A landing-gear leg (spec 2.6): a strut with a spring and a damper (2.208) ending in a wheel
// whose tyre grips the ground with static, kinetic and rolling friction (2.209), with brakes and
// nose-wheel steering.
//
// Contact (2.206)-(2.207): the strut is the segment from its attachment point to the bottom of
// the unloaded wheel; the ground is the plane of the terrain sample under that wheel (its
// elevation and normal), taken once per step by update() and kept among the leg's discrete states
// for the next step's evaluations (ground_plane.h gives the error of that, bounded by the change
// of slope times the step's travel). The plane is placed in the local NED frame of the body origin, using
// the body's height above the ellipsoid: over the few metres the gear spans the ellipsoid's
// curvature moves a wheel by less than a micrometre ((3 m)^2 / 2R), so the ellipsoid is taken as
// flat under the aircraft. The terrain itself is sampled under each wheel (a heightfield may
// differ between wheels), at the wheel's horizontal offset converted to latitude and longitude
// with a mean Earth radius (only to choose where to sample). The leg then works in body axes,
// where its strut, its wheel and the body's rates live: each evaluation turns the kept plane and
// the anchor into them, and nothing else changes frame (docs/performance.md, "The leg in body axes").
//
// Friction: the tyre's contact patch is tied to an anchor point on the ground by a stiff
// spring-damper ("bristle"), scaled by the normal force, whose force is limited by the friction
// coefficient: mu_static while the tyre sticks, mu_kinetic once it slips. The anchor is a discrete
// state (in ECEF), advanced once per step by update(): it follows the contact point so that the
// spring never exceeds the limit (sliding), and stays put otherwise (sticking, so a braked
// aircraft stands still on a slope without creeping or chattering). A wheel that is free to roll
// has no grip along its rolling direction but the rolling friction (and a partial brake's
// friction): there the anchor follows at the rolling/brake limit; a fully braked wheel (brake
// input 1 or the parking brake) is locked and grips in all directions.
#include <array>
#include <optional>
#include <span>

#include <Eigen/Core>

#include "fdm/force_model.h"
#include "fdm/ground_plane.h"
#include "fdm/terrain.h"

namespace fdm {

/// Friction coefficients of a tyre on a surface.
struct TyreFriction {
  double mu_static = 0.9;
  double mu_kinetic = 0.75;
  double mu_rolling = 0.0135;
};

/// Mid-range values of the spec's tables 2-3 (static, kinetic) and 2-4 (rolling). Surfaces the
/// tables do not give are assumptions: grass as dirt; rolling on snow as dirt's low end (0.03),
/// on ice as concrete; water: none (a wheel does not touch water: see LandingGearLeg).
TyreFriction surface_friction(Surface surface, bool wet);

enum class BrakeGroup { None, Left, Right };

struct LandingGearParams {
  // Body axes (x forward, y right, z down) from the vehicle's reference point (the body origin) [m].
  Eigen::Vector3d attachment_body_m = Eigen::Vector3d::Zero();  // top of the strut
  Eigen::Vector3d contact_body_m = Eigen::Vector3d::Zero();     // bottom of the unloaded wheel
  double spring_N_per_m = 0.0;
  double damping_N_s_per_m = 0.0;                 // while compressing
  std::optional<double> rebound_damping_N_s_per_m;  // while extending (default: the same)
  /// The strut's maximum compression along it. Beyond it the strut bottoms out: a stop
  /// kBottomingStiffnessRatio times stiffer than the spring (see LandingGearLeg). Unset: no stop
  /// (the spring goes on linearly, as before strokes existed).
  std::optional<double> stroke_m;
  /// The tyre's coefficients on every surface; unset: by the surface (surface_friction()).
  std::optional<TyreFriction> friction;
  BrakeGroup brake = BrakeGroup::None;
  /// The brake's friction at full input as a fraction of the tyre's (a partial input scales it).
  double max_brake_fraction = 1.0;
  /// Steering angle at full pedal (Controls::yaw = +1 turns the wheel right), about the strut.
  double max_steer_rad = 0.0;
  /// Displacement of the tyre from its anchor at which the bristle spring reaches mu_static F_N
  /// (its stiffness is mu_static F_N / this), and the bristle's damping ratio (per the share
  /// F_N / g of the mass the leg carries: the bristle mode's frequency is sqrt(mu_s g / this)).
  double breakaway_m = 0.01;
  double bristle_damping_ratio = 0.7;
  /// A slipping tyre sticks again below this slip speed [m/s].
  double stick_speed_mps = 0.05;
};

/// What a leg does at one instant (for the force model and for instruments and tests).
struct GearContact {
  bool in_contact = false;
  double compression_m = 0.0;       // along the strut (x of 2.208)
  double compression_rate_mps = 0.0;
  bool bottomed = false;            // compressed beyond the stroke: the stop pushes too
  double normal_force_N = 0.0;      // F_N >= 0, along the terrain normal
  Eigen::Vector3d contact_body_m = Eigen::Vector3d::Zero();   // the point where it acts
  Eigen::Vector3d contact_ecef_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_ned = Eigen::Vector3d(0, 0, -1);
  Eigen::Vector3d rolling_ned = Eigen::Vector3d(1, 0, 0);     // the wheel's rolling direction, in the plane
  Eigen::Vector3d lateral_ned = Eigen::Vector3d(0, 1, 0);
  Eigen::Vector3d velocity_ned_mps = Eigen::Vector3d::Zero();  // of the contact point over the ground, in the plane
  Eigen::Vector3d friction_ned_N = Eigen::Vector3d::Zero();
  bool locked = false;              // fully braked
  double brake = 0.0;               // the brake input in use, 0..1
  TyreFriction mu;
  double mu_rolling_limit = 0.0;    // friction available along the rolling direction (rolling + brake)
  bool slipping = false;            // the tyre slips (kinetic friction)
  Eigen::Vector3d anchor_offset_ned_m = Eigen::Vector3d::Zero();  // contact point minus anchor, in the plane
  ForcesMoments forces;             // body axes, about the body origin
};

// Bottoming: past its stroke s a strut is solid, and the load goes through the tyre and the
// structure. The normal force gains k_stop (x - s) with k_stop = kBottomingStiffnessRatio x k: the
// force is continuous at x = s (only its slope jumps, from k to 11 k), so the integrator sees no
// step. Why 10: an aircraft tyre's vertical stiffness is several times the strut's (a 5.00-5
// tyre, some 150-250 kN/m, against the C172 main leg's 79 kN/m), and the airframe behind it
// stiffer still; a solid stop (100 k or more) would put the leg's mode beyond the step's reach
// (sqrt(11) raises it from about 13 to 44 rad/s for a C172 main leg, 0.22 rad per 5 ms step,
// well inside RK4's stability; 101 k would give 0.66).
inline constexpr double kBottomingStiffnessRatio = 10.0;

class LandingGearLeg final : public ForceModel {
 public:
  explicit LandingGearLeg(LandingGearParams p);
  const LandingGearParams& params() const { return p_; }

  // Discrete states: the anchor in ECEF (3), whether it is set (1), whether the tyre slips (1),
  // the ground's plane under the wheel taken at the step's start (ground_plane.h).
  enum Discrete : std::size_t {
    kAnchorX, kAnchorY, kAnchorZ, kAnchorSet, kSlipping, kGroundPlane,
    kDiscreteCount = kGroundPlane + kGroundPlaneSize
  };
  std::size_t discrete_state_count() const override { return kDiscreteCount; }
  void initialize(std::span<double> continuous, std::span<double> discrete) const override;
  ForcesMoments compute_with_state(const FlightConditions& c, std::span<const double> continuous,
                                   std::span<const double> discrete, std::span<double> continuous_dot) const override;
  void update(const FlightConditions& c, std::span<const double> continuous, std::span<double> discrete,
              double dt_s) const override;

  /// The contact and its forces given the discrete states, its directions in the body origin's NED
  /// frame: the record, for instruments and tests (the force path does not build it). Pure.
  GearContact evaluate(const FlightConditions& c, std::span<const double> discrete) const;
  /// The unloaded wheel's distance from the body origin and the 1 m of above_highest_ground():
  /// deeper than the wheel can be below the origin in any attitude.
  std::optional<double> ground_reach_m() const override { return p_.contact_body_m.norm() + kClearance_m; }
  void read(const FlightConditions& c, std::span<const double> continuous, std::span<const double> discrete,
            ComponentReadings& readings) const override;

 private:
  /// No terrain, or the unloaded wheel more than kClearance_m above the terrain's highest point:
  /// no contact. The metre covers the Earth's curvature over the leg's length many times over.
  static constexpr double kClearance_m = 1.0;
  bool above_highest_ground(const FlightConditions& c) const;
  /// The contact in body axes (landing_gear.cpp): the one core of the force path
  /// (compute_with_state), of update() and of the record (evaluate()), for a wheel not above the
  /// highest ground (its callers look first). False: no contact.
  struct BodyContact;
  bool contact_in_body_axes(const FlightConditions& c, std::span<const double> discrete, BodyContact& k) const;
  /// The tyre's friction and the leg's force and moment of a contact (update() needs neither).
  void add_forces(BodyContact& k) const;
  /// The wheel's rolling direction in body axes, steered by steer_rad about the strut.
  Eigen::Vector3d steered_forward_body(double steer_rad) const;
  LandingGearParams p_;
  Eigen::Vector3d strut_unit_body_;  // e_s in body axes, down the strut (a constant of the leg)
  static constexpr int kSurfaces = static_cast<int>(Surface::Water) + 1;
  static std::size_t surface_slot(Surface s, bool wet) { return 2 * static_cast<std::size_t>(s) + (wet ? 1 : 0); }
  /// What the tyre has on a surface: its coefficients and the bristle's stiffness s0 and damping
  /// s1 per unit normal force (landing_gear.cpp); they depend on the surface alone.
  struct Grip {
    TyreFriction mu;
    double s0_per_m = 0.0;
    double s1_s_per_m = 0.0;
  };
  std::array<Grip, 2 * kSurfaces> grip_{};  // each surface, dry and wet
};

}  // namespace fdm
