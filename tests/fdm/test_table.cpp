// Clamped linear interpolation tables (fdm/table.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "fdm/table.h"

namespace {

using fdm::Breakpoints;
using fdm::Table1D;
using fdm::Table2D;
using fdm::Table3D;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Linear interpolation of a function that is linear in each axis is exact up to rounding:
// values here are O(10), so a few ulp is ~1e-14 and 1e-12 is a safe bound.
constexpr double kExact = 1e-12;

// Deliberately non-uniform breakpoints.
const std::vector<double> kX{-3.0, -1.0, 0.0, 0.5, 2.0, 7.0};
const std::vector<double> kY{-2.0, 1.0, 1.5, 4.0};
const std::vector<double> kZ{0.0, 0.25, 3.0};

double f1(double x) { return 2.0 * x + 1.0; }
double f2(double x, double y) { return 2.0 * x + 3.0 * y + 1.0; }
double f3(double x, double y, double z) { return 2.0 * x + 3.0 * y - z + 1.0; }
// Bilinear (x y) and trilinear (x y z) terms are also reproduced exactly by multilinear interpolation.
double g3(double x, double y, double z) { return 0.5 * x * y * z - x * z + 4.0 * y - 2.0; }

double clamp_to(const std::vector<double>& b, double v) { return std::min(std::max(v, b.front()), b.back()); }

Table1D make1(double (*f)(double)) {
  std::vector<double> y;
  for (double x : kX) y.push_back(f(x));
  return Table1D(kX, y);
}
Table2D make2(double (*f)(double, double)) {
  std::vector<double> v;
  for (double x : kX)
    for (double y : kY) v.push_back(f(x, y));  // row-major: v[i * ny + j]
  return Table2D(kX, kY, v);
}
Table3D make3(double (*f)(double, double, double)) {
  std::vector<double> v;
  for (double x : kX)
    for (double y : kY)
      for (double z : kZ) v.push_back(f(x, y, z));  // v[(i * ny + j) * nz + k]
  return Table3D(kX, kY, kZ, v);
}

// Sample points: every breakpoint, midpoints, random interior points and points outside.
std::vector<double> samples(const std::vector<double>& b, unsigned seed) {
  std::vector<double> s = b;
  for (std::size_t i = 0; i + 1 < b.size(); ++i) s.push_back(0.5 * (b[i] + b[i + 1]));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(b.front(), b.back());
  for (int i = 0; i < 20; ++i) s.push_back(u(rng));
  s.push_back(b.front() - 10.0);
  s.push_back(b.front() - 1e-9);
  s.push_back(b.back() + 1e-9);
  s.push_back(b.back() + 1e6);
  s.push_back(-kInf);
  s.push_back(kInf);
  return s;
}

TEST(Table1D, BreakpointsInteriorAndClamped) {
  const Table1D t = make1(f1);
  for (std::size_t i = 0; i < kX.size(); ++i) EXPECT_EQ(t(kX[i]), f1(kX[i])) << "at breakpoint " << i;
  for (double x : samples(kX, 1)) EXPECT_NEAR(t(x), f1(clamp_to(kX, x)), kExact) << x;
  // Clamped means exactly the end values.
  EXPECT_EQ(t(-100.0), f1(kX.front()));
  EXPECT_EQ(t(100.0), f1(kX.back()));
  // A non-linear table: interpolation is linear between breakpoints, not the underlying curve.
  const Table1D sq({0.0, 1.0, 3.0}, {0.0, 1.0, 9.0});
  EXPECT_DOUBLE_EQ(sq(0.5), 0.5);
  EXPECT_DOUBLE_EQ(sq(2.0), 5.0);
  EXPECT_DOUBLE_EQ(sq(2.5), 7.0);
}

TEST(Table2D, BreakpointsInteriorAndClamped) {
  const Table2D t = make2(f2);
  for (double x : kX)
    for (double y : kY) EXPECT_EQ(t(x, y), f2(x, y)) << x << "," << y;
  for (double x : samples(kX, 2))
    for (double y : samples(kY, 3)) EXPECT_NEAR(t(x, y), f2(clamp_to(kX, x), clamp_to(kY, y)), kExact) << x << "," << y;
  // The storage order: a table that is only a function of y must not depend on x.
  std::vector<double> v;
  for (std::size_t i = 0; i < kX.size(); ++i)
    for (std::size_t j = 0; j < kY.size(); ++j) v.push_back(static_cast<double>(j));
  const Table2D only_y(kX, kY, v);
  EXPECT_DOUBLE_EQ(only_y(-2.0, 1.25), 1.5);
  EXPECT_DOUBLE_EQ(only_y(5.0, 1.25), 1.5);
}

TEST(Table3D, LinearFunctionReproducedEverywhere) {
  const Table3D t = make3(f3);
  const Table3D tg = make3(g3);
  for (double x : kX)
    for (double y : kY)
      for (double z : kZ) {
        EXPECT_EQ(t(x, y, z), f3(x, y, z));
        EXPECT_NEAR(tg(x, y, z), g3(x, y, z), kExact);
      }
  for (double x : samples(kX, 4))
    for (double y : samples(kY, 5))
      for (double z : samples(kZ, 6)) {
        const double cx = clamp_to(kX, x), cy = clamp_to(kY, y), cz = clamp_to(kZ, z);
        EXPECT_NEAR(t(x, y, z), f3(cx, cy, cz), kExact) << x << "," << y << "," << z;
        EXPECT_NEAR(tg(x, y, z), g3(cx, cy, cz), kExact) << x << "," << y << "," << z;
      }
}

// Clamping returns the end values themselves, not an ulp off (a + (b - a) * 1 != b in general,
// e.g. 0.1 + (-0.3 - 0.1) = -0.30000000000000004).
TEST(Table, ClampedValuesAreExactlyTheEndValues) {
  const Table1D t({0.0, 1.0}, {0.1, -0.3});
  EXPECT_EQ(t(1.0), -0.3);
  EXPECT_EQ(t(5.0), -0.3);
  EXPECT_EQ(t(-5.0), 0.1);
  const Table2D t2({0.0, 1.0}, {0.0, 1.0}, {0.7, 0.1, 0.1, -0.3});
  EXPECT_EQ(t2(9.0, 9.0), -0.3);
  EXPECT_EQ(t2(-9.0, -9.0), 0.7);
  const Table3D t3({0.0, 1.0}, {0.0, 1.0}, {0.0, 1.0}, {0.2, 0.7, 0.7, 0.1, 0.7, 0.1, 0.1, -0.3});
  EXPECT_EQ(t3(9.0, 9.0, 9.0), -0.3);
  EXPECT_EQ(t3(1.0, 1.0, 1.0), -0.3);
  EXPECT_EQ(t3(-1.0, -1.0, -1.0), 0.2);
}

TEST(Table, SingleBreakpointTables) {
  const Table1D t1({2.0}, {5.0});
  EXPECT_EQ(t1(-1.0), 5.0);
  EXPECT_EQ(t1(2.0), 5.0);
  EXPECT_EQ(t1(1e9), 5.0);
  // One breakpoint on one axis: a function of the other axis only.
  const Table2D t2({1.0}, {0.0, 10.0}, {3.0, 13.0});
  EXPECT_DOUBLE_EQ(t2(-5.0, 5.0), 8.0);
  EXPECT_DOUBLE_EQ(t2(7.0, 20.0), 13.0);
  const Table2D t2b({0.0, 2.0}, {4.0}, {1.0, 5.0});
  EXPECT_DOUBLE_EQ(t2b(1.0, -3.0), 3.0);
  const Table3D t3({0.0}, {1.0}, {2.0}, {42.0});
  EXPECT_EQ(t3(9.0, -9.0, 0.0), 42.0);
  const Table3D t3b({0.0, 1.0}, {5.0}, {0.0, 2.0}, {0.0, 2.0, 10.0, 12.0});  // f = 10 x + z
  EXPECT_DOUBLE_EQ(t3b(0.5, 100.0, 1.0), 6.0);
  const Breakpoints one({3.0});
  EXPECT_EQ(one.locate(10.0).index, 0u);
}

// NaN in: no crash, no out-of-range read. The result is NaN or one of the table's values
// (the implementation clamps NaN to the low end).
TEST(Table, NaNInputDoesNotCrash) {
  const Table1D t1 = make1(f1);
  const Table2D t2 = make2(f2);
  const Table3D t3 = make3(f3);
  auto ok = [](double v, double lo, double hi) { return std::isnan(v) || (v >= lo && v <= hi); };
  const double v1 = t1(kNaN);
  EXPECT_TRUE(ok(v1, f1(kX.front()), f1(kX.back()))) << v1;
  const double v2 = t2(kNaN, 1.0);
  EXPECT_TRUE(ok(v2, f2(kX.front(), 1.0), f2(kX.back(), 1.0))) << v2;
  const double v3 = t3(0.0, kNaN, kNaN);
  EXPECT_TRUE(ok(v3, f3(0.0, kY.front(), kZ.back()), f3(0.0, kY.back(), kZ.front()))) << v3;
  const Breakpoints::Cell c = Breakpoints(kX).locate(kNaN);
  EXPECT_LT(c.index + 1, kX.size());
  EXPECT_FALSE(c.fraction < 0.0 || c.fraction > 1.0);
  EXPECT_NO_THROW(Table1D({1.0}, {2.0})(kNaN));
}

TEST(Table, ConstructorErrors) {
  // Non-increasing breakpoints: decreasing, and repeated.
  EXPECT_THROW(Breakpoints({0.0, 2.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(Breakpoints({0.0, 1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(Table1D({1.0, 0.0}, {0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(Table2D({0.0, 1.0}, {5.0, 5.0}, {0, 0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(Table3D({0.0, 1.0}, {0.0}, {2.0, -1.0}, {0, 0, 0, 0}), std::invalid_argument);
  // No breakpoints at all.
  EXPECT_THROW(Breakpoints(std::vector<double>{}), std::invalid_argument);
  EXPECT_THROW(Table1D({}, {}), std::invalid_argument);
  // Non-finite breakpoints.
  EXPECT_THROW(Breakpoints({0.0, kNaN, 2.0}), std::invalid_argument);
  EXPECT_THROW(Breakpoints({kNaN}), std::invalid_argument);
  EXPECT_THROW(Breakpoints({0.0, kInf}), std::invalid_argument);
  EXPECT_THROW(Breakpoints({-kInf, 0.0}), std::invalid_argument);
  // Wrong number of values.
  EXPECT_THROW(Table1D({0.0, 1.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(Table1D({0.0, 1.0}, {1.0, 2.0, 3.0}), std::invalid_argument);
  EXPECT_THROW(Table2D({0.0, 1.0}, {0.0, 1.0, 2.0}, std::vector<double>(5, 0.0)), std::invalid_argument);
  EXPECT_THROW(Table2D({0.0, 1.0}, {0.0, 1.0, 2.0}, std::vector<double>(7, 0.0)), std::invalid_argument);
  EXPECT_THROW(Table3D({0.0, 1.0}, {0.0, 1.0}, {0.0, 1.0}, std::vector<double>(7, 0.0)), std::invalid_argument);
  EXPECT_THROW(Table3D({0.0, 1.0}, {0.0, 1.0}, {0.0, 1.0}, std::vector<double>(9, 0.0)), std::invalid_argument);
  // And the right numbers do not throw.
  EXPECT_NO_THROW(Table3D({0.0, 1.0}, {0.0, 1.0, 2.0}, {0.0}, std::vector<double>(6, 0.0)));
}

// 1e6 non-uniform breakpoints: the binary search must find the right cell everywhere.
// x_i = i + 0.4 sin(i) is strictly increasing (slope >= 0.6) and y = 3 x - 7 is linear, so every
// lookup is exact up to rounding of values of order 3e6: ~1e-9 is a few ulp there.
TEST(Table, LargeTable) {
  constexpr std::size_t n = 1000000;
  std::vector<double> x(n), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = static_cast<double>(i) + 0.4 * std::sin(static_cast<double>(i));
    y[i] = 3.0 * x[i] - 7.0;
  }
  const Breakpoints b(x);
  const Table1D t(x, y);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(x.front(), x.back());
  for (int k = 0; k < 100000; ++k) {
    const double v = u(rng);
    const Breakpoints::Cell c = b.locate(v);
    ASSERT_LT(c.index + 1, n);
    ASSERT_LE(x[c.index], v) << v;
    ASSERT_LE(v, x[c.index + 1]) << v;
    ASSERT_GE(c.fraction, 0.0);
    ASSERT_LE(c.fraction, 1.0);
    ASSERT_NEAR(t(v), 3.0 * v - 7.0, 1e-8) << v;
  }
  for (std::size_t i : {std::size_t{0}, std::size_t{1}, n / 2, n - 2, n - 1}) {
    EXPECT_EQ(t(x[i]), y[i]) << i;
  }
  EXPECT_EQ(t(-1e9), y.front());
  EXPECT_EQ(t(1e9), y.back());
}

}  // namespace
