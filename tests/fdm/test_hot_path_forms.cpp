// The cheaper forms of the derivative's hot path (docs/performance.md) give bit for bit what the
// plain forms give: the table search without a branch and its uniform-grid index against
// std::upper_bound, the angles that a local flow computes on demand, the body's alpha alone
// against aero_angles. EXPECT_EQ on doubles: the claim is identity, not closeness.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "fdm/aero_surface.h"
#include "fdm/flight_conditions.h"
#include "fdm/rotations.h"
#include "fdm/table.h"

namespace {

// The interpolation as it was written with std::upper_bound (clamped at both ends, exact there).
double reference_lookup(const std::vector<double>& x, const std::vector<double>& y, double q) {
  if (x.size() == 1) return y[0];
  if (!(q > x.front())) return y.front();
  if (q >= x.back()) return y.back();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), q) - x.begin()) - 1;
  const double t = (q - x[i]) / (x[i + 1] - x[i]);
  return t == 1.0 ? y[i + 1] : y[i] + (y[i + 1] - y[i]) * t;
}

// Beyond both ends, on each breakpoint and next to it, and `random` points between the ends.
std::vector<double> table_queries(const std::vector<double>& x, int random, std::mt19937& rng) {
  std::vector<double> queries{x.front() - 1.0, x.back() + 1.0};
  for (const double b : x) {
    queries.push_back(b);
    queries.push_back(std::nextafter(b, -1e300));
    queries.push_back(std::nextafter(b, 1e300));
  }
  std::uniform_real_distribution<double> inside(x.front(), x.back());
  for (int k = 0; k < random; ++k) queries.push_back(inside(rng));
  return queries;
}

TEST(HotPathForms, TableSearchFindsTheCellStdUpperBoundFinds) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> step(0.01, 2.0), value(-3.0, 3.0);
  for (int table = 0; table < 300; ++table) {
    const std::size_t n = 1 + table % 41;  // 1 to 41 breakpoints: every parity of the halving
    std::vector<double> x(n), y(n);
    double at = value(rng);
    for (std::size_t i = 0; i < n; ++i) x[i] = (at += step(rng)), y[i] = value(rng);
    const fdm::Table1D t(x, y);
    for (const double q : table_queries(x, 50, rng)) ASSERT_EQ(t(q), reference_lookup(x, y, q)) << "n " << n << ", x " << q;
  }
  // NaN clamps low, as before.
  const fdm::Table1D t({0.0, 1.0, 2.0}, {5.0, 6.0, 7.0});
  EXPECT_EQ(t(std::numeric_limits<double>::quiet_NaN()), 5.0);
}

// The uniform-grid index finds the cell std::upper_bound finds, and so does the binary search it
// falls back on where the breakpoints bunch up: evenly spread tables (indexed), tables spaced
// geometrically (a ratio of 1.3 bunches them: the binary search) and the shipped kinds of spacing
// in between, with queries on, just below and just above each breakpoint and at random.
TEST(HotPathForms, TheTableIndexFindsTheCellStdUpperBoundFinds) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> value(-3.0, 3.0), jitter(0.9, 1.1);
  int indexed = 0, searched = 0;
  for (int table = 0; table < 600; ++table) {
    const std::size_t n = 3 + table % 97;
    const int kind = table % 3;  // 0 even, 1 nearly even (+-10 %), 2 geometric
    std::vector<double> x(n), y(n);
    double at = value(rng), step = 0.0175;
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = at, y[i] = value(rng);
      at += kind == 0 ? 0.0175 : kind == 1 ? 0.0175 * jitter(rng) : (step *= 1.3);
    }
    const fdm::Table1D t(x, y);
    (t.x().indexed() ? indexed : searched) += 1;
    for (const double q : table_queries(x, 200, rng)) ASSERT_EQ(t(q), reference_lookup(x, y, q)) << "n " << n << ", x " << q;
  }
  EXPECT_GT(indexed, 300);  // both ways of searching were tried
  EXPECT_GT(searched, 100);
}

TEST(HotPathForms, LocalFlowAnglesAreThoseOfAeroAngles) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> component(-80.0, 80.0);
  std::vector<Eigen::Vector3d> velocities{Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 5.0, 0.0),
                                          Eigen::Vector3d(-3.0, 0.0, 0.0), Eigen::Vector3d(0.0, 0.0, -2.0)};
  for (int k = 0; k < 2000; ++k) velocities.emplace_back(component(rng), component(rng), component(rng));
  for (const Eigen::Vector3d& v : velocities) {
    fdm::FlightConditions c;
    c.vel_air_body_mps = v;
    c.omega_air_body_rps = Eigen::Vector3d::Zero();
    c.air.density_kg_m3 = 1.0;
    const fdm::LocalFlow flow = fdm::local_flow(c, Eigen::Vector3d::Zero());
    const fdm::AeroAngles expected = fdm::aero_angles(v);
    ASSERT_EQ(flow.alpha_rad(), expected.alpha_rad) << v.transpose();
    ASSERT_EQ(flow.beta_rad(), expected.beta_rad) << v.transpose();
    ASSERT_EQ(c.alpha_rad(), expected.alpha_rad) << v.transpose();
  }
}

TEST(HotPathForms, TablesAskOnlyForTheAnglesTheyRead) {
  fdm::FlightConditions c;
  c.vel_air_body_mps = Eigen::Vector3d(50.0, 4.0, 3.0);
  c.omega_air_body_rps = Eigen::Vector3d::Zero();
  const fdm::LocalFlow flow = fdm::local_flow(c, Eigen::Vector3d::Zero());
  fdm::AngleTables of_alpha, of_beta;
  of_alpha.pitch = fdm::Table1D({-1.0, 1.0}, {1.0, -1.0});
  of_beta.yaw = fdm::Table1D({-1.0, 1.0}, {-1.0, 1.0});
  EXPECT_EQ(of_alpha.angles_read(flow).alpha_rad, flow.alpha_rad());
  EXPECT_EQ(of_alpha.angles_read(flow).beta_rad, 0.0);
  EXPECT_EQ(of_beta.angles_read(flow).alpha_rad, 0.0);
  EXPECT_EQ(of_beta.angles_read(flow).beta_rad, flow.beta_rad());
}

// One search for three tables on the same breakpoints gives each table's own lookup bit for bit,
// at and between the breakpoints, beyond both ends and at NaN; tables on other breakpoints are not
// found shared (their cells differ, and a shared search there would read the wrong cell).
TEST(HotPathForms, OneSearchForTablesOnTheSameBreakpointsIsEachTablesLookup) {
  const std::vector<double> beta{-0.349, 0.0, 0.349}, flap{0.0, 0.1745, 0.349, 0.5236};
  fdm::AngleTables t;
  t.side_force = fdm::Table1D(beta, {0.137, 0.0, -0.137});
  t.roll = fdm::Table1D(beta, {0.2353, 0.0, -0.2353});
  t.yaw = fdm::Table1D(beta, {-0.1498, 0.0, 0.1498});
  t.lift = fdm::Table1D(flap, {0.0, 0.2, 0.3, 0.35});
  t.drag = fdm::Table1D(flap, {0.0, 0.0186, 0.0319, 0.0427});
  t.pitch = fdm::Table1D({0.0, 0.2, 0.4, 0.6}, {0.0, -0.0654, -0.0981, -0.114});  // other breakpoints
  const fdm::AngleTables::SharedSearches shared = t.shared_searches();
  EXPECT_TRUE(shared.beta);
  EXPECT_FALSE(shared.alpha);
  const fdm::AngleTables::SharedSearches all{true, true};
  EXPECT_TRUE(fdm::CoefficientTriple::shared(t.lift, t.drag, t.lift));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(-0.8, 0.8);
  std::vector<double> points{std::numeric_limits<double>::quiet_NaN(), -1e9, 1e9};
  for (double b : beta) points.insert(points.end(), {b, std::nextafter(b, -1.0), std::nextafter(b, 1.0)});
  for (double f : flap) points.insert(points.end(), {f, std::nextafter(f, -1.0), std::nextafter(f, 1.0)});
  for (int i = 0; i < 2000; ++i) points.push_back(x(rng));
  for (double p : points) {
    const fdm::Coefficients once = t({p, p}, shared), each = t({p, p});
    ASSERT_EQ(std::bit_cast<std::uint64_t>(once.side), std::bit_cast<std::uint64_t>(each.side)) << p;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(once.roll), std::bit_cast<std::uint64_t>(each.roll)) << p;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(once.yaw), std::bit_cast<std::uint64_t>(each.yaw)) << p;
    const auto lift_drag = fdm::CoefficientTriple{t.lift, t.drag, t.lift}(p, true);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(lift_drag.a), std::bit_cast<std::uint64_t>(t.lift(p))) << p;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(lift_drag.b), std::bit_cast<std::uint64_t>(t.drag(p))) << p;
  }
  // Forced on tables that do not share: the pitch read at the flaps' cell and fraction is wrong.
  EXPECT_NE(t(fdm::AeroAngles{0.3, 0.0}, all).pitch, t(fdm::AeroAngles{0.3, 0.0}).pitch);
}

}  // namespace
