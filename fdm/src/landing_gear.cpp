#include "fdm/landing_gear.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "fdm/ground_plane.h"

namespace fdm {

namespace {

constexpr double kG0 = 9.80665;            // scales the bristle damping (per share F_N / g of the mass)

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace

TyreFriction surface_friction(Surface surface, bool wet) {
  switch (surface) {
    case Surface::Concrete: return wet ? TyreFriction{0.7, 0.55, 0.0135} : TyreFriction{0.9, 0.75, 0.0135};
    case Surface::Tarmac: return wet ? TyreFriction{0.45, 0.35, 0.011} : TyreFriction{0.75, 0.65, 0.011};
    case Surface::Dirt:
    case Surface::Grass: return wet ? TyreFriction{0.35, 0.25, 0.085} : TyreFriction{0.55, 0.25, 0.085};
    case Surface::Snow: return {0.25, 0.25, 0.03};
    case Surface::Ice: return {0.10, 0.075, 0.0135};
    case Surface::Water: return {0.0, 0.0, 0.0};
  }
  return {};
}

LandingGearLeg::LandingGearLeg(LandingGearParams p) : p_(std::move(p)) {
  const auto bad = [](const char* what) { throw std::invalid_argument(std::string("landing gear: ") + what); };
  if (!finite(p_.attachment_body_m) || !finite(p_.contact_body_m) ||
      !((p_.contact_body_m - p_.attachment_body_m).norm() > 1e-6))
    bad("the strut needs distinct, finite attachment and contact points");
  if (!(p_.spring_N_per_m > 0.0) || !std::isfinite(p_.spring_N_per_m)) bad("the spring constant must be positive");
  if (!(p_.damping_N_s_per_m >= 0.0) || !std::isfinite(p_.damping_N_s_per_m)) bad("the damping must be >= 0");
  if (p_.rebound_damping_N_s_per_m &&
      (!(*p_.rebound_damping_N_s_per_m >= 0.0) || !std::isfinite(*p_.rebound_damping_N_s_per_m)))
    bad("the rebound damping must be >= 0");
  if (p_.friction && !(p_.friction->mu_static >= 0.0 && p_.friction->mu_kinetic >= 0.0 &&
                       p_.friction->mu_rolling >= 0.0 && p_.friction->mu_static < 10.0))
    bad("friction coefficients must be >= 0");
  if (!(p_.max_brake_fraction >= 0.0 && p_.max_brake_fraction <= 1.0)) bad("the brake fraction must be in 0..1");
  if (!(std::abs(p_.max_steer_rad) < 1.6)) bad("the steering angle must be below 90 degrees");
  if (!(p_.breakaway_m > 0.0) || !std::isfinite(p_.breakaway_m)) bad("the breakaway displacement must be positive");
  if (!(p_.bristle_damping_ratio >= 0.0) || !std::isfinite(p_.bristle_damping_ratio))
    bad("the bristle damping ratio must be >= 0");
  if (!(p_.stick_speed_mps > 0.0) || !std::isfinite(p_.stick_speed_mps)) bad("the stick speed must be positive");
  const double strut_m = (p_.contact_body_m - p_.attachment_body_m).norm();
  strut_unit_body_ = (p_.contact_body_m - p_.attachment_body_m).normalized();
  // The tyre's grip on each surface, worked out here: its coefficients (the leg's own, or the
  // surface's), the bristle's stiffness per unit normal force s0 = mu_s / breakaway, and its
  // damping s1 for the damping ratio on the share F_N / g of the mass.
  for (int surface = 0; surface < kSurfaces; ++surface)
    for (const bool wet : {false, true}) {
      const Surface sf = static_cast<Surface>(surface);
      Grip& g = grip_[surface_slot(sf, wet)];
      g.mu = p_.friction ? *p_.friction : surface_friction(sf, wet);
      g.s0_per_m = g.mu.mu_static / p_.breakaway_m;
      g.s1_s_per_m = 2.0 * p_.bristle_damping_ratio * std::sqrt(g.s0_per_m * kG0) / kG0;
    }
  if (p_.stroke_m && !(*p_.stroke_m > 0.0 && *p_.stroke_m <= strut_m))
    bad("the stroke must be positive and no longer than the strut");
}

void LandingGearLeg::read(const FlightConditions& c, std::span<const double>, std::span<const double> d,
                          ComponentReadings& readings) const {
  const GearContact g = evaluate(c, d);
  if (g.in_contact) ++readings.wheels_on_ground;
  if (g.bottomed && g.compression_m - *p_.stroke_m > readings.bottomed_compression_m - readings.bottomed_stroke_m) {
    readings.bottomed_compression_m = g.compression_m;
    readings.bottomed_stroke_m = *p_.stroke_m;
  }
}

void LandingGearLeg::initialize(std::span<double>, std::span<double> d) const {
  std::fill(d.begin(), d.end(), 0.0);  // no anchor, not slipping
}

bool LandingGearLeg::above_highest_ground(const FlightConditions& c) const {
  if (c.terrain == nullptr) return true;
  // Only the wheel's depth below the body origin is needed (the down row of T_ned_from_body).
  const double re_down = c.T_body_from_ned.col(2).dot(p_.contact_body_m);
  return c.position.height_m - re_down > c.terrain->highest_elevation_m() + kClearance_m;
}

// The leg works in body axes, where its strut, its wheel's direction and the rates live: the
// ground's plane is turned into them once (ground_plane.h), and nothing else needs a frame. Only
// the record (evaluate()) turns its directions to NED, and update() the anchor to ECEF.
struct LandingGearLeg::BodyContact {
  double x = 0.0, x_dot = 0.0;  // compression along the strut and its rate (2.207)
  bool bottomed = false;
  double fn = 0.0;              // F_N (2.208)
  Eigen::Vector3d contact_m, n, er, el;  // contact point; normal, rolling and lateral directions
  // In the plane, along er and el: the contact point's velocity over the ground, and the contact
  // point's offset from its anchor (none without one).
  double vr_mps = 0.0, vl_mps = 0.0, anchor_r_m = 0.0, anchor_l_m = 0.0;
  double slip_speed_mps = 0.0;  // what sticks or slips: all of it when locked, else its lateral part
  Eigen::Vector3d friction_N;
  TyreFriction mu;
  bool locked = false, slipping = false;
  double brake = 0.0, mu_rolling_limit = 0.0;
  double mu_t = 0.0;                      // the friction coefficient in use: static or kinetic
  double s0_per_m = 0.0, s1_s_per_m = 0.0;  // the bristle's, per unit normal force
  ForcesMoments forces;  // about the body origin (add_forces())
};

Eigen::Vector3d LandingGearLeg::steered_forward_body(double steer_rad) const {
  // Body x turned by steer_rad about the strut e_s (Rodrigues): the first column of the rotation,
  // x cos + (e_s x x) sin + e_s (e_s . x)(1 - cos), as Eigen::AngleAxisd's matrix has it (the
  // same products in the same order, to the bit) without the other two columns.
  const Eigen::Vector3d& a = strut_unit_body_;
  const double s = std::sin(steer_rad), c = std::cos(steer_rad);
  const double c1_ax = (1.0 - c) * a.x();
  return {c1_ax * a.x() + c, c1_ax * a.y() + s * a.z(), c1_ax * a.z() - s * a.y()};
}

bool LandingGearLeg::contact_in_body_axes(const FlightConditions& c, std::span<const double> d, BodyContact& k) const {
  // The terrain under the unloaded wheel (the callers have seen that it is not above the highest
  // ground: in flight they stop there, before this).
  const Eigen::Vector3d& re = p_.contact_body_m;
  // The plane kept at the step's start (ground_plane.h), or the terrain asked now.
  const BodyGround ground = ground_under_body(c, re, d.subspan(kGroundPlane, kGroundPlaneSize));
  if (ground.surface == Surface::Water) return false;  // flotation is not the wheels' business
  const Eigen::Vector3d& n = ground.normal_body;
  // (2.206): the unloaded wheel is s_e above the plane (along its normal); above it, no contact
  // and none of the work below (the common case in flight).
  const double se = ground.height_along_normal_m(re);
  if (!(se < 0.0) || !std::isfinite(se)) return false;

  // (2.207): with the strut's unit vector e_s (down the strut), the wheel reaches the plane after
  // moving x = s_e / (n . e_s) up the strut: u = 1 - x / L. Beyond the stroke the strut bottoms
  // (the stop below); without one, and beyond the strut's top (u < 0), the spring goes on linearly.
  const Eigen::Vector3d& es = strut_unit_body_;
  const double n_es = n.dot(es);
  if (!(n_es < -1e-6)) return false;  // strut parallel to the ground or pointing away from it

  // The body turns relative to the ground: the unloaded wheel moves at v + omega x r_e, and the
  // strut's direction changes at omega x e_s (a plane fixed to the Earth).
  const Eigen::Vector3d omega = c.omega_air_body_rps;  // relative to the Earth
  const Eigen::Vector3d& vel_body = c.vel_body_mps;
  const Eigen::Vector3d ve = vel_body + omega.cross(re);
  const Eigen::Vector3d es_dot = omega.cross(es);
  k.x = se / n_es;
  k.x_dot = (n.dot(ve) * n_es - se * n.dot(es_dot)) / (n_es * n_es);
  k.n = n;
  k.contact_m = re - k.x * es;
  // (2.208), pushing only; past the stroke, the bottoming stop (landing_gear.h).
  const double damping = k.x_dot >= 0.0 ? p_.damping_N_s_per_m : p_.rebound_damping_N_s_per_m.value_or(p_.damping_N_s_per_m);
  double spring_N = p_.spring_N_per_m * k.x;
  k.bottomed = p_.stroke_m && k.x > *p_.stroke_m;
  if (k.bottomed) spring_N += kBottomingStiffnessRatio * p_.spring_N_per_m * (k.x - *p_.stroke_m);
  k.fn = std::max(0.0, spring_N + damping * k.x_dot);

  // The wheel's rolling direction: body x turned by the steering about the strut, in the plane.
  const double steer = std::clamp(c.controls.yaw, -1.0, 1.0) * p_.max_steer_rad;
  // Straight ahead (most legs, and the nose wheel without pedal), body x itself: the rotation by
  // 0 is the identity, to the bit.
  const Eigen::Vector3d f = steer == 0.0 ? Eigen::Vector3d::UnitX() : steered_forward_body(steer);
  Eigen::Vector3d er = f - f.dot(n) * n;
  const double er_norm = er.norm();
  if (er_norm < 1e-6) {
    er = n.unitOrthogonal();  // nose straight down: any direction
  } else {
    er /= er_norm;  // normalize(), without its second square root
  }
  k.er = er;
  k.el = er.cross(n);  // to the right

  // The contact point r_e - x e_s moves at v + omega x r_e - x (omega x e_s) - x_dot e_s.
  const Eigen::Vector3d vc = ve - k.x * es_dot - k.x_dot * es;
  // Its components along er and el, both in the plane (perpendicular to n): those of vc itself.
  k.vr_mps = vc.dot(er);
  k.vl_mps = vc.dot(k.el);

  const Grip& grip = grip_[surface_slot(ground.surface, ground.wet)];
  k.mu = grip.mu;
  double brake = 0.0;
  if (p_.brake == BrakeGroup::Left) brake = c.controls.brake_left;
  if (p_.brake == BrakeGroup::Right) brake = c.controls.brake_right;
  brake = std::isfinite(brake) ? std::clamp(brake, 0.0, 1.0) : 0.0;
  k.locked = p_.brake != BrakeGroup::None && (c.controls.parking_brake || brake >= 1.0);
  k.brake = k.locked ? 1.0 : brake;

  const bool anchored = d[kAnchorSet] > 0.5;
  const double vr = k.vr_mps, vl = k.vl_mps;
  k.slip_speed_mps = k.locked ? std::sqrt(vr * vr + vl * vl) : std::abs(vl);
  k.slipping = anchored ? d[kSlipping] > 0.5 : k.slip_speed_mps > p_.stick_speed_mps;
  if (anchored) {
    // The anchor from the body origin, both ~6.4e6 m from the Earth's centre: the difference first.
    const Eigen::Vector3d anchor_ecef(d[kAnchorX], d[kAnchorY], d[kAnchorZ]);
    const Eigen::Vector3d off = k.contact_m - c.T_ecef_from_body.transpose() * (anchor_ecef - c.pos_ecef_m);
    k.anchor_r_m = off.dot(er);  // its part in the plane: along er and el
    k.anchor_l_m = off.dot(k.el);
  }
  const double mu_t = k.slipping ? k.mu.mu_kinetic : k.mu.mu_static;
  k.mu_t = mu_t;
  k.mu_rolling_limit = k.locked ? mu_t : std::min(mu_t, k.mu.mu_rolling + k.brake * p_.max_brake_fraction * mu_t);
  k.s0_per_m = grip.s0_per_m;  // the constructor's
  k.s1_s_per_m = grip.s1_s_per_m;
  return true;
}

void LandingGearLeg::add_forces(BodyContact& k) const {
  // The bristle, per unit normal force: pulled back to its anchor, damped by the slip velocity.
  double fr = -(k.s0_per_m * k.anchor_r_m + k.s1_s_per_m * k.vr_mps);
  double fl = -(k.s0_per_m * k.anchor_l_m + k.s1_s_per_m * k.vl_mps);
  if (!k.locked) fr = std::clamp(fr, -k.mu_rolling_limit, k.mu_rolling_limit);
  // Per unit normal force, of order mu: no overflow for hypot to guard against.
  const double mag = std::sqrt(fr * fr + fl * fl);
  if (mag > k.mu_t) {
    fr *= k.mu_t / mag;
    fl *= k.mu_t / mag;
  }
  k.friction_N = k.fn * (fr * k.er + fl * k.el);

  k.forces.force_body_N = k.fn * k.n + k.friction_N;
  k.forces.moment_body_Nm = k.contact_m.cross(k.forces.force_body_N);
}

GearContact LandingGearLeg::evaluate(const FlightConditions& c, std::span<const double> d) const {
  BodyContact k;
  if (above_highest_ground(c) || !contact_in_body_axes(c, d, k)) return {};
  add_forces(k);
  const Eigen::Matrix3d T_ned_from_body = c.T_body_from_ned.transpose();
  return {.in_contact = true, .compression_m = k.x, .compression_rate_mps = k.x_dot, .bottomed = k.bottomed,
          .normal_force_N = k.fn, .contact_body_m = k.contact_m,
          .contact_ecef_m = c.pos_ecef_m + c.T_ecef_from_body * k.contact_m,
          .normal_ned = T_ned_from_body * k.n, .rolling_ned = T_ned_from_body * k.er,
          .lateral_ned = T_ned_from_body * k.el, .velocity_ned_mps = T_ned_from_body * (k.vr_mps * k.er + k.vl_mps * k.el),
          .friction_ned_N = T_ned_from_body * k.friction_N, .locked = k.locked, .brake = k.brake, .mu = k.mu,
          .mu_rolling_limit = k.mu_rolling_limit, .slipping = k.slipping,
          .anchor_offset_ned_m = T_ned_from_body * (k.anchor_r_m * k.er + k.anchor_l_m * k.el), .forces = k.forces};
}

ForcesMoments LandingGearLeg::compute_with_state(const FlightConditions& c, std::span<const double>,
                                                 std::span<const double> discrete, std::span<double>) const {
  // In flight, nothing, before any work; else the forces alone, without the record's frames.
  if (above_highest_ground(c)) return {};
  BodyContact k;
  if (!contact_in_body_axes(c, discrete, k)) return {};
  add_forces(k);
  return k.forces;
}

void LandingGearLeg::update(const FlightConditions& c, std::span<const double>, std::span<double> d, double) const {
  // In the air: no anchor and no plane; the next touchdown sets a new one.
  const auto release = [d] { std::fill(d.begin(), d.end(), 0.0); };
  if (above_highest_ground(c)) return release();
  // The plane under the wheel for the next step's four evaluations, taken here at its start.
  keep_ground_plane(c, c.T_body_from_ned.transpose() * p_.contact_body_m, d.subspan(kGroundPlane, kGroundPlaneSize));
  BodyContact k;
  if (!contact_in_body_axes(c, d, k) || !(k.fn > 0.0)) return release();
  const double s0 = k.s0_per_m;
  double dr = k.anchor_r_m, dl = k.anchor_l_m;
  bool slipping = k.slipping;
  // A wheel that rolls lets its anchor follow along the rolling direction beyond the rolling and
  // brake friction; a tyre whose spring exceeds the static limit breaks away and slips at the
  // kinetic one, with the anchor trailing at that limit.
  if (!k.locked) dr = std::clamp(dr, -k.mu_rolling_limit / s0, k.mu_rolling_limit / s0);
  const double mag = std::sqrt(dr * dr + dl * dl);  // metres at most: no overflow for hypot to guard against
  if (!slipping && mag > k.mu.mu_static / s0) slipping = true;
  const double limit = (slipping ? k.mu.mu_kinetic : k.mu.mu_static) / s0;
  if (mag > limit) {
    dr *= limit / mag;
    dl *= limit / mag;
  }
  if (slipping && k.slip_speed_mps < p_.stick_speed_mps) slipping = false;

  const Eigen::Vector3d anchor = c.pos_ecef_m + c.T_ecef_from_body * (k.contact_m - (dr * k.er + dl * k.el));
  d[kAnchorX] = anchor.x();
  d[kAnchorY] = anchor.y();
  d[kAnchorZ] = anchor.z();
  d[kAnchorSet] = 1.0;
  d[kSlipping] = slipping ? 1.0 : 0.0;
}

}  // namespace fdm
