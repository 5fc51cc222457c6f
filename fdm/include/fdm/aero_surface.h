#pragma once
// Shared pieces of the aerodynamic surface models (spec 2.5): the local flow at a point of the
// body (2.48-2.50), coefficient tables, and the coefficients turned into body-axis forces and
// moments (2.53-2.60).
//
// Sign conventions of the coefficients are those of the usual aircraft data (JSBSim's, say):
//   C_D > 0 opposes the air-relative velocity, C_Y > 0 to the right (along y_a), C_L > 0 "up",
//   perpendicular to the velocity in the body x-z plane (towards -z_body for small alpha);
//   C_l > 0 right wing down, C_m > 0 nose up, C_n > 0 nose right, about the conventional
//   stability axes (x forward along the velocity's projection on the body x-z plane, z down).
// The spec's aerodynamic and stability axes (2.45, 2.47) are the conventional ones turned 180 deg
// about y: x_a = -V/|V| (drag is along +x_a), z_a is "lift up". So (2.53)-(2.58) read
//   F_a = q S [C_D, C_Y, C_L],   M_s = q S c [-C_l, C_m, -C_n],
// with q the local dynamic pressure, and F_b = T(alpha, beta) F_a, M_b = T(alpha) M_s + r x F_b.
#include <optional>

#include <Eigen/Core>

#include "fdm/flight_conditions.h"
#include "fdm/rigid_body.h"
#include "fdm/rotations.h"
#include "fdm/table.h"

namespace fdm {

/// The air-relative flow at a point r of the body: V = V_air + Omega x r (2.50) with its angles
/// (2.48, 2.49, alpha = atan2(w, u), see rotations.h) and dynamic pressure. All zero at rest.
struct LocalFlow {
  Eigen::Vector3d vel_body_mps = Eigen::Vector3d::Zero();
  double speed_mps = 0.0;
  double dynamic_pressure_Pa = 0.0;
  /// The angles, those of aero_angles(vel_body_mps), each computed when asked (its atan2 or
  /// asin): a fin reads no alpha, a tail or a wing without sideslip tables no beta.
  double alpha_rad() const;
  double beta_rad() const;
  AeroAngles angles() const { return {alpha_rad(), beta_rad()}; }
  // Their sines and cosines, from the velocity's components (no trigonometric calls):
  // cos(alpha) = u / sqrt(u^2 + w^2), sin(beta) = v / V, cos(beta) = sqrt(u^2 + w^2) / V.
  double sin_alpha = 0.0, cos_alpha = 1.0, sin_beta = 0.0, cos_beta = 1.0;
};
LocalFlow local_flow(const FlightConditions& c, const Eigen::Vector3d& r_body_m);

/// A coefficient as a function of one variable (an angle or a deflection in radians), linearly
/// interpolated and clamped at the ends; an absent table is zero.
class Coefficient {
 public:
  Coefficient() = default;
  Coefficient(Table1D table) : table_(std::move(table)) {}  // NOLINT: implicit on purpose
  static Coefficient constant(double value) { return Coefficient(Table1D({0.0}, {value})); }
  double operator()(double x) const { return table_ ? (*table_)(x) : 0.0; }
  bool empty() const { return !table_.has_value(); }
  /// The last breakpoint (0 when empty): beyond it the coefficient holds its end value.
  double last_breakpoint() const { return table_ ? table_->x().values().back() : 0.0; }
  /// Whether both are tables on the same breakpoints: then one search serves both (at()).
  bool same_breakpoints(const Coefficient& o) const {
    return table_ && o.table_ && table_->x().values() == o.table_->x().values();
  }
  /// The cell of x among the breakpoints, and the value in a cell found on the same breakpoints
  /// (operator()(x) is at(locate(x))). Not for an empty coefficient.
  Breakpoints::Cell locate(double x) const { return table_->x().locate(x); }
  double at(Breakpoints::Cell cell) const { return table_->at(cell); }

 private:
  std::optional<Table1D> table_;
};

/// The six coefficients of a surface at one instant (signs as above).
struct Coefficients {
  double drag = 0.0, side = 0.0, lift = 0.0;  // C_D, C_Y, C_L
  double roll = 0.0, pitch = 0.0, yaw = 0.0;  // C_l, C_m, C_n
};

/// Three coefficients of one variable (a surface's of alpha, of beta, of its flap deflection),
/// with one breakpoint search for the three when their tables share their breakpoints.
struct CoefficientTriple {
  const Coefficient &a, &b, &c;
  /// All three are tables on the same breakpoints (worked out once, by the component).
  static bool shared(const Coefficient& a, const Coefficient& b, const Coefficient& c) {
    return a.same_breakpoints(b) && a.same_breakpoints(c);
  }
  struct Values {
    double a, b, c;
  };
  // Always inline (GCC declines at -O3, and the call costs what the shared search saves).
  [[gnu::always_inline]] Values operator()(double x, bool one_search) const {
    if (!one_search) return {a(x), b(x), c(x)};
    const Breakpoints::Cell cell = a.locate(x);
    return {a.at(cell), b.at(cell), c.at(cell)};
  }
};

/// The basic coefficient tables of a surface or body: C_L, C_D, C_m of alpha and C_Y, C_l, C_n of
/// beta [rad].
struct AngleTables {
  Coefficient lift, drag, pitch;      // of alpha
  Coefficient side_force, roll, yaw;  // of beta
  Coefficients operator()(const AeroAngles& a) const { return (*this)(a, {}); }
  /// Whether the three tables of alpha, and those of beta, share their breakpoints: then one
  /// search serves the three (the same cells, so the same numbers). A component works it out
  /// once, for its own tables.
  struct SharedSearches {
    bool alpha = false, beta = false;
  };
  SharedSearches shared_searches() const {
    return {CoefficientTriple::shared(lift, drag, pitch), CoefficientTriple::shared(side_force, roll, yaw)};
  }
  /// The same as operator()(a), given these tables' shared_searches().
  Coefficients operator()(const AeroAngles& a, SharedSearches shared) const;
  /// The flow's angles that these tables read; an angle that no table reads is left 0.
  AeroAngles angles_read(const LocalFlow& flow) const;
};

/// A control surface moved by a normalized input: deflection = input * max_deflection [rad] for a
/// positive input and input * max_negative_deflection for a negative one (most surfaces travel
/// further one way: the C172's elevator 28 deg up, 23 down), and its effect on one coefficient,
/// linear in the deflection.
struct ControlSurface {
  double max_deflection_rad = 0.0;
  double max_negative_deflection_rad = 0.0;
  double effect_per_rad = 0.0;
  static ControlSurface symmetric(double max_deflection, double effect) { return {max_deflection, max_deflection, effect}; }
  double deflection_rad(double input) const {
    return input * (input >= 0.0 ? max_deflection_rad : max_negative_deflection_rad);
  }
  double increment(double deflection) const { return effect_per_rad * deflection; }
};

/// Forces (2.53-2.55, 2.59) and moments (2.56-2.58, 2.60) in body axes about the body origin of
/// a surface of area S and reference length c whose coefficients act at r_body_m.
ForcesMoments surface_forces(const LocalFlow& flow, const Coefficients& k, double area_m2, double length_m,
                             const Eigen::Vector3d& r_body_m);

/// Throws std::invalid_argument unless value is finite and not negative.
void require_non_negative(double value, const char* what);

}  // namespace fdm
