// The ground's plane kept for a step (fdm/ground_plane.h): within the triangle it was taken in it
// is the heightfield itself, and a wheel rolling across a triangle's edge within the step feels
// the force of asking the terrain at each evaluation within the bound the header gives (the
// change of gradient across the edge times the step's travel).
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "fdm/ground_plane.h"
#include "fdm/half_wing.h"
#include "fdm/heightfield_terrain.h"
#include "fdm/landing_gear.h"
#include "fdm/simulation.h"

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kStep_s = 0.005;  // the C172's step
constexpr double kRoll_mps = 30.0;  // a take-off roll: 0.15 m per step

const fdm::HeightfieldTerrain& field() {
  static const fdm::HeightfieldTerrain f(fdm::default_heightfield());
  return f;
}

fdm::Environment on_field() {
  fdm::Environment env;
  env.terrain = std::shared_ptr<const fdm::Terrain>(&field(), [](const fdm::Terrain*) {});
  return env;
}

Vector2d gradient_abc(const fdm::HeightfieldTerrain& f, int i, int j) {
  return Vector2d(f.node_height(i + 1, j) - f.node_height(i, j), f.node_height(i + 1, j + 1) - f.node_height(i + 1, j)) /
         f.parameters().cell_m;
}
Vector2d gradient_acd(const fdm::HeightfieldTerrain& f, int i, int j) {
  return Vector2d(f.node_height(i + 1, j + 1) - f.node_height(i, j + 1), f.node_height(i, j + 1) - f.node_height(i, j)) /
         f.parameters().cell_m;
}

// The cell within 4 km of the field whose two triangles differ most in gradient (slopes below
// 0.3): the diagonal u = v between triangle ACD (u < v) and ABC (u > v) is the sharpest edge.
struct Edge {
  Vector2d on_diagonal_en_m;  // the diagonal's midpoint
  Vector2d across;            // unit, from ACD into ABC
  Vector2d g_before, g_after;
};
Edge sharpest_edge() {
  const fdm::HeightfieldTerrain& f = field();
  Edge best;
  double best_change = -1.0;
  for (int j = 0; j + 1 < f.nodes_per_side(); ++j)
    for (int i = 0; i + 1 < f.nodes_per_side(); ++i) {
      const Vector2d centre = f.node_en(i, j) + Vector2d::Constant(0.5 * f.parameters().cell_m);
      if (centre.norm() > 4000.0) continue;
      const Vector2d a = gradient_acd(f, i, j), b = gradient_abc(f, i, j);
      if (a.norm() > 0.3 || b.norm() > 0.3 || (a - b).norm() <= best_change) continue;
      best_change = (a - b).norm();
      best = {centre, Vector2d(1.0, -1.0).normalized(), a, b};
    }
  return best;
}

// A level body whose wheel, 1 m straight below it, is `compression_m` into the ground at `en`,
// moving at kRoll_mps along `dir` and along the slope `g` under it.
fdm::RigidBodyState wheel_at(const Vector2d& en, double compression_m, const Vector2d& dir, const Vector2d& g) {
  fdm::InitialConditions ic;
  ic.position = field().geodetic_from_local(en, field().height_at(en) + 1.0 - compression_m);
  ic.attitude.heading_rad = std::atan2(dir.x(), dir.y());
  ic.vel_ned_mps = Vector3d(dir.y(), dir.x(), -g.dot(dir)) * kRoll_mps;
  return fdm::initial_state(ic, on_field());
}

fdm::LandingGearLeg main_leg() {  // a C172 main leg's spring and damper, the strut vertical
  fdm::LandingGearParams p;
  p.contact_body_m = Vector3d(0, 0, 1.0);
  p.attachment_body_m = Vector3d(0, 0, 0.5);
  p.spring_N_per_m = 5400 * 4.4482216152605 / 0.3048;
  p.damping_N_s_per_m = 1600 * 4.4482216152605 / 0.3048;
  return fdm::LandingGearLeg(p);
}

std::vector<double> unset() { return std::vector<double>(fdm::LandingGearLeg::kDiscreteCount, 0.0); }

TEST(GroundPlane, TheKeptPlaneIsTheTriangleItWasTakenIn) {
  const Edge e = sharpest_edge();
  const fdm::Environment env = on_field();
  // 2 m inside triangle ACD from the diagonal, then points 0.3 m around it in the same triangle.
  const Vector2d start = e.on_diagonal_en_m - 2.0 * e.across;
  const fdm::FlightConditions c0 = fdm::flight_conditions(wheel_at(start, 0.0, e.across, e.g_before), env);
  std::vector<double> kept(fdm::kGroundPlaneSize);
  const Vector3d below(0, 0, 1.0);
  fdm::keep_ground_plane(c0, below, kept);
  for (const Vector2d& step : {Vector2d(0.3, 0.0), Vector2d(0.0, -0.3), Vector2d(-0.2, 0.2)}) {
    const fdm::FlightConditions c = fdm::flight_conditions(wheel_at(start + step, 0.05, e.across, e.g_before), env);
    const fdm::LocalGround by_plane = fdm::ground_under(c, below, kept);
    const fdm::LocalGround asked = fdm::ask_ground_under(c, below);
    // The asked sample places the point on a sphere of the mean radius, the heightfield's chart
    // by the reference point's radii: their scales differ by up to 1e-3 here (mean against
    // meridian radius 6e-4, the chart's east scale 4 km from the reference 5e-4), so the heights
    // by |g| 0.3 m 1e-3; 1e-8 m for ECEF's rounding (ulp(6.4e6 m) = 1e-9 m, a few of them). The
    // plane's normal is the triangle's, fixed in ECEF: the asked one is in the NED frame of each
    // place, which turns by 0.3 m / R = 5e-8 rad between them.
    EXPECT_NEAR(by_plane.height_along_normal_m(below), asked.height_along_normal_m(below),
                e.g_before.norm() * 0.3 * 1e-3 + 1e-8);
    EXPECT_LT((by_plane.normal_ned - asked.normal_ned).norm(), 1e-7);
    EXPECT_EQ(by_plane.surface, asked.surface);
  }
}

TEST(GroundPlane, AWheelRollingAcrossATriangleEdgeFeelsTheExactForceWithinTheBound) {
  const Edge e = sharpest_edge();
  ASSERT_GT((e.g_after - e.g_before).norm(), 0.01) << "no edge sharp enough to tell the two apart";
  const fdm::Environment env = on_field();
  const fdm::LandingGearLeg leg = main_leg();
  // The plane taken at the step's start 0.05 m before the edge; the wheel then rolls one step's
  // travel (0.15 m) across it, 0.1 m into the ground under it, moving along the first triangle.
  const double travel_m = kRoll_mps * kStep_s;
  const Vector2d start = e.on_diagonal_en_m - 0.05 * e.across;
  std::vector<double> d = unset();
  const fdm::FlightConditions c0 = fdm::flight_conditions(wheel_at(start, 0.1, e.across, e.g_before), env);
  leg.update(c0, {}, d, kStep_s);  // takes the plane (and sets the anchor)
  ASSERT_GE(d[fdm::LandingGearLeg::kGroundPlane + fdm::kGroundPlaneSize - 1], 1.0) << "no plane kept";
  fdm::RigidBodyState s1 = wheel_at(start + travel_m * e.across, 0.1, e.across, e.g_before);
  const fdm::FlightConditions c1 = fdm::flight_conditions(s1, env);
  std::vector<double> asking = d;
  std::fill_n(asking.begin() + fdm::LandingGearLeg::kGroundPlane, fdm::kGroundPlaneSize, 0.0);
  const fdm::GearContact kept = leg.evaluate(c1, d), exact = leg.evaluate(c1, asking);
  ASSERT_TRUE(kept.in_contact && exact.in_contact);
  // The bound: the height under the wheel differs by |dg| (travel past the edge) <= |dg| d, and
  // the normal by |dn|; with the strut within acos(|n . e_s|) of the normal, the compression by
  // |dg| d / |n . e_s| and its rate by |dn| v / |n . e_s|, so the normal force by k and c times
  // those. The products of two differences (|dg| |dn| d, 1e-4 of it here) are inside 2 %.
  const Vector3d n_before = Vector3d(-e.g_before.y(), -e.g_before.x(), -1.0).normalized();
  const Vector3d n_after = Vector3d(-e.g_after.y(), -e.g_after.x(), -1.0).normalized();
  const double cos_strut = std::min(-n_before.z(), -n_after.z());
  const double past_edge_m = travel_m - 0.05;
  const double speed_mps = kRoll_mps * std::hypot(1.0, e.g_before.dot(e.across));
  const double k = leg.params().spring_N_per_m, c = leg.params().damping_N_s_per_m;
  const double bound_N =
      1.02 * (k * (e.g_after - e.g_before).norm() * past_edge_m + c * (n_after - n_before).norm() * speed_mps) / cos_strut;
  EXPECT_LE(std::abs(kept.normal_force_N - exact.normal_force_N), bound_N)
      << "kept " << kept.normal_force_N << " N, asked " << exact.normal_force_N << " N";
  // It is the edge that makes the difference: a step that stays before it (0.04 m back) agrees
  // to the placement's 1e-3 in height and the NED frame's turn 0.04 m / R in the normal (the
  // test above), far inside that bound.
  const fdm::FlightConditions before_edge =
      fdm::flight_conditions(wheel_at(start - 0.04 * e.across, 0.1, e.across, e.g_before), env);
  EXPECT_NEAR(leg.evaluate(before_edge, d).normal_force_N, leg.evaluate(before_edge, asking).normal_force_N,
              (k * e.g_before.norm() * 0.04 * 1e-3 + c * speed_mps * 0.04 / 6.3e6) / cos_strut + 1e-3);
  EXPECT_GT(bound_N, 100.0 * (k * e.g_before.norm() * 0.04 * 1e-3 + c * speed_mps * 0.04 / 6.3e6));
  // And the next step takes the new triangle's plane: exact again.
  leg.update(c1, {}, d, kStep_s);
  EXPECT_NEAR(leg.evaluate(c1, d).normal_force_N, exact.normal_force_N, 1e-6 * exact.normal_force_N);
}

// A kept plane serves only points within kGroundPlaneReach_m of where it was taken: a state put
// 10 m away (a rewind, a set_state) asks the terrain again, in body axes (the gear) as in NED
// (the half-wing), and within reach the kept plane answers. The ground here steps up 3 cm from
// 5 m north of the equator on, so the two planes differ by what a test can see.
TEST(GroundPlane, BeyondItsReachTheTerrainIsAskedAgain) {
  class Stepped final : public fdm::Terrain {
   public:
    fdm::TerrainSample at(const fdm::Geodetic& where) const override {
      fdm::TerrainSample s;
      s.elevation_m = where.latitude_rad * 6.37e6 > 5.0 ? 0.03 : 0.0;
      return s;
    }
  };
  fdm::Environment env;
  env.terrain = std::make_shared<Stepped>();
  const auto wheel_in_ground = [&](double north_m) {  // 0.05 m into the low ground, at rest
    fdm::InitialConditions ic;
    ic.position = {north_m / 6.37e6, 0.0, 0.95};
    return fdm::flight_conditions(fdm::initial_state(ic, env), env);
  };
  const fdm::LandingGearLeg leg = main_leg();
  std::vector<double> d = unset();
  leg.update(wheel_in_ground(0.0), {}, d, kStep_s);  // the low plane kept
  const std::span<const double> kept(d.data() + fdm::LandingGearLeg::kGroundPlane, fdm::kGroundPlaneSize);
  ASSERT_TRUE(fdm::ground_plane_kept(kept));
  const Vector3d wheel_body(0, 0, 1.0), wheel_ned(0, 0, 1.0);  // level: the same vector
  // 10 m north, on the high ground: asked, 3 cm more compression (1e-6 m: the Earth's curvature
  // over 10 m, 8e-6 m, does not enter: both answers take the plane under the wheel).
  const fdm::FlightConditions far = wheel_in_ground(10.0);
  EXPECT_NEAR(leg.evaluate(far, d).compression_m, 0.08, 1e-6);
  EXPECT_EQ(leg.evaluate(far, d).compression_m, leg.evaluate(far, unset()).compression_m);
  EXPECT_NEAR(fdm::ground_under_body(far, wheel_body, kept).height_along_normal_m(wheel_body), -0.08, 1e-6);
  EXPECT_NEAR(fdm::ground_under(far, wheel_ned, kept).height_along_normal_m(wheel_ned), -0.08, 1e-6);
  // 1 m north, still on the low ground and within reach: the kept plane (the Earth's curvature
  // over 1 m, 8e-8 m, is the difference from asking).
  const fdm::FlightConditions near = wheel_in_ground(1.0);
  EXPECT_NEAR(leg.evaluate(near, d).compression_m, 0.05, 1e-6);
  EXPECT_NEAR(fdm::ground_under_body(near, wheel_body, kept).height_along_normal_m(wheel_body), -0.05, 1e-6);
  // ... and, the plane taken 4 m north, 1.5 m on (past the step, within reach): still the kept
  // low plane, the error the header bounds (a step is the worst of edges).
  leg.update(wheel_in_ground(4.0), {}, d, kStep_s);
  EXPECT_NEAR(leg.evaluate(wheel_in_ground(5.5), d).compression_m, 0.05, 1e-6);
  EXPECT_NEAR(leg.evaluate(wheel_in_ground(5.5), unset()).compression_m, 0.08, 1e-6);
}

// Flat ground (the default terrain) goes through the same path: the kept plane is the tangent
// plane, and the ellipsoid's curvature over a step's travel is d^2 / 2R.
TEST(GroundPlane, FlatGroundThroughTheKeptPlane) {
  fdm::Environment env;  // FlatTerrain at 0 m
  fdm::InitialConditions ic;
  ic.position = {0.8, 0.1, 0.9};
  ic.vel_ned_mps = Vector3d(kRoll_mps, 0, 0);
  const fdm::LandingGearLeg leg = main_leg();
  std::vector<double> d = unset();
  leg.update(fdm::flight_conditions(fdm::initial_state(ic, env), env), {}, d, kStep_s);
  ic.position.latitude_rad += kRoll_mps * kStep_s / 6.37e6;
  const fdm::FlightConditions c1 = fdm::flight_conditions(fdm::initial_state(ic, env), env);
  const double travel_m = kRoll_mps * kStep_s;
  const double sag_m = travel_m * travel_m / (2.0 * 6.3e6);
  // 1e-8 m: ECEF's rounding (ulp(6.4e6 m) = 1e-9 m, a few of them).
  EXPECT_NEAR(leg.evaluate(c1, d).compression_m, leg.evaluate(c1, unset()).compression_m, sag_m + 1e-8);
  EXPECT_NEAR(leg.evaluate(c1, d).compression_m, 0.1, sag_m + 1e-8);
}

// The half-wing's ground effect reads the plane kept under its aerodynamic centre: within the
// triangle, the height it gives is the asked one to the placement's 1e-3 (the first test), so
// the forces agree to the factors' slopes times that.
TEST(GroundPlane, TheGroundEffectReadsTheKeptPlane) {
  fdm::HalfWingData w;
  w.aerodynamic_centre_body_m = Vector3d(0.2, 2.5, -0.3);
  w.area_m2 = 8.0;
  w.chord_m = 1.5;
  w.tables.lift = fdm::Table1D({-0.5, 0.5}, {-2.5, 2.5});
  w.tables.drag = fdm::Table1D({-0.5, 0.5}, {0.08, 0.08});
  w.ground_effect.lift_factor = fdm::Table1D({0.0, 1.0}, {1.2, 1.0});  // slope 0.2 per span
  w.ground_effect.drag_factor = fdm::Table1D({0.0, 1.0}, {0.5, 1.0});  // 0.5 per span
  w.ground_effect.span_m = 10.0;
  w.ground_effect.zero_lift_drag = 0.03;
  const fdm::HalfWing wing(w);
  ASSERT_EQ(wing.discrete_state_count(), fdm::kGroundPlaneSize);
  const Edge e = sharpest_edge();
  const fdm::Environment env = on_field();
  const auto flying = [&](const Vector2d& en) {  // 3 m above the ground, 30 m/s, 6 deg nose up
    fdm::InitialConditions ic;
    ic.position = field().geodetic_from_local(en, field().height_at(en) + 3.0);
    ic.attitude.heading_rad = std::atan2(e.across.x(), e.across.y());
    ic.attitude.pitch_rad = 0.1;
    ic.vel_ned_mps = Vector3d(e.across.y(), e.across.x(), 0.0) * kRoll_mps;
    return fdm::flight_conditions(fdm::initial_state(ic, env), env);
  };
  const Vector2d start = e.on_diagonal_en_m - 3.0 * e.across;  // the centre 2.5 m aside: still in ACD
  std::vector<double> d(fdm::kGroundPlaneSize, 0.0);
  wing.update(flying(start), {}, d, kStep_s);
  ASSERT_TRUE(fdm::ground_plane_kept(d));
  const fdm::FlightConditions c1 = flying(start - 0.3 * e.across);
  const Vector3d kept = wing.compute_with_state(c1, {}, d, {}).force_body_N, asked = wing.compute(c1).force_body_N;
  // dk/dh: 0.02 and 0.05 per metre; the factors at least 0.5; the height within |g| 0.3 m 1e-3.
  const double dh_m = e.g_before.norm() * 0.3 * 1e-3 + 1e-8;
  EXPECT_LE((kept - asked).norm(), asked.norm() / 0.5 * (0.02 + 0.05) * dh_m + 1e-9 * asked.norm());
  // The ground effect is there to be read: 3 m up, k_L about 1.14, not the far 1.
  EXPECT_GT(wing.ground_effect(3.0).lift, 1.1);
  // Out of the ground effect's reach the update keeps no plane.
  fdm::InitialConditions high;
  high.position = field().geodetic_from_local(start, field().highest_elevation_m() + 500.0);
  high.vel_ned_mps = Vector3d(kRoll_mps, 0, 0);
  wing.update(fdm::flight_conditions(fdm::initial_state(high, env), env), {}, d, kStep_s);
  EXPECT_FALSE(fdm::ground_plane_kept(d));
}

}  // namespace
