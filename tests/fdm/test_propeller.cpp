// Fixed-pitch propeller (fdm/propeller.h), spec 2.8.2, with the JSBSim prop_75in2f tables of the
// Cessna 172P from ../shared/refdata/propeller; and the static full-throttle rpm with the IO-320.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include "fdm/atmosphere.h"
#include "fdm/piston_engine.h"
#include "fdm/propeller.h"
#include "fdm/table.h"
#include "support/c172_propulsion.h"
#include "support/refdata.h"

namespace {

using fdm::FixedPitchPropeller;
using fdm::Table1D;
using flightsim::test::CsvTable;

constexpr double kPi = std::numbers::pi;
constexpr double kIn_m = 0.0254;  // exact
constexpr double kHp_W = 745.69987158227022;  // mechanical horsepower, 550 ft lbf/s
constexpr double kInHg_Pa = 3386.389;
using flightsim::test::rad_s;

// CSV reading belongs to the tests: the vehicle-file format will bring tables into the library.
struct Columns {
  std::vector<double> x, y;
};
Columns read_columns(const std::string& file, const std::string& x, const std::string& y) {
  const CsvTable t = CsvTable::read(flightsim::test::refdata_dir() / "propeller" / file);
  Columns c;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    c.x.push_back(t.number(i, x));
    c.y.push_back(t.number(i, y));
  }
  return c;
}
Table1D table(const Columns& c) { return Table1D(c.x, c.y); }

double diameter_75in2f_m() {
  const CsvTable s = CsvTable::read(flightsim::test::refdata_dir() / "propeller" / "jsbsim_propellers_summary.csv");
  for (std::size_t i = 0; i < s.rows(); ++i)
    if (s.text(i, "file") == "prop_75in2f") {
      EXPECT_EQ(s.text(i, "diameter_unit"), "IN");
      return s.number(i, "diameter") * kIn_m;
    }
  ADD_FAILURE() << "prop_75in2f not in the summary";
  return 75.0 * kIn_m;
}

struct Prop75 {
  Columns ct = read_columns("prop_75in2f_C_THRUST.csv", "J", "C_THRUST");
  Columns cp = read_columns("prop_75in2f_C_POWER.csv", "J", "C_POWER");
  Columns ct_mach = read_columns("prop_75in2f_CT_MACH.csv", "tip_mach", "CT_MACH");
  Columns cp_mach = read_columns("prop_75in2f_CP_MACH.csv", "tip_mach", "CP_MACH");
  double d_m = diameter_75in2f_m();
  FixedPitchPropeller with_mach() const { return {d_m, table(ct), table(cp), table(ct_mach), table(cp_mach)}; }
  FixedPitchPropeller without_mach(double d = 0.0) const { return {d > 0.0 ? d : d_m, table(ct), table(cp)}; }
};

// Not a namespace-scope constant: the atmosphere's layer table is initialized dynamically in another TU.
const fdm::AtmosphereState& sea_level() {
  static const fdm::AtmosphereState s = fdm::Atmosphere().at_geometric(0.0);
  return s;
}

// Coefficients recovered from the outputs by inverting (2.219), (2.220).
double ct_of(const fdm::PropellerOutput& o, double rho, double n, double d) { return o.thrust_N / (rho * n * n * std::pow(d, 4)); }
double cp_of(const fdm::PropellerOutput& o, double rho, double n, double d) { return o.power_W / (rho * n * n * n * std::pow(d, 5)); }

TEST(Propeller, ReproducesTablePointsAndInterpolatesLinearly) {
  const Prop75 p;
  const FixedPitchPropeller prop = p.with_mach();  // 1200 rpm: tip Mach < 0.85 up to J = 5, factors 1
  const double n = 1200.0 / 60.0, rho = sea_level().density_kg_m3;
  // Up to an ulp or two in J = V / (n D) times the slope (< 0.2): 1e-12 is far below the 3-digit table data.
  constexpr double kTol = 1e-12;
  // C_T and C_P have different breakpoints (2.3 and 2.4 before the last): each against its own.
  auto check = [&](const Columns& c, auto coefficient, const char* what) {
    for (std::size_t i = 0; i < c.x.size(); ++i) {
      const auto o = prop.evaluate(2.0 * kPi * n, c.x[i] * n * p.d_m, sea_level());
      ASSERT_LT(o.tip_mach, 0.85) << "J = " << c.x[i];
      EXPECT_NEAR(coefficient(o), c.y[i], kTol) << what << " at J = " << c.x[i];
      if (i + 1 == c.x.size()) break;
      for (double f : {0.25, 0.5, 0.9}) {
        const double jm = c.x[i] + f * (c.x[i + 1] - c.x[i]);
        const auto m = prop.evaluate(2.0 * kPi * n, jm * n * p.d_m, sea_level());
        EXPECT_NEAR(coefficient(m), c.y[i] + f * (c.y[i + 1] - c.y[i]), kTol) << what << " at J = " << jm;
      }
    }
  };
  check(p.ct, [&](const fdm::PropellerOutput& o) { return ct_of(o, rho, n, p.d_m); }, "C_T");
  check(p.cp, [&](const fdm::PropellerOutput& o) { return cp_of(o, rho, n, p.d_m); }, "C_P");
}

TEST(Propeller, ScalesAsRhoN2D4AndRhoN3D5) {
  const Prop75 p;
  const FixedPitchPropeller a = p.without_mach();
  const FixedPitchPropeller b = p.without_mach(1.5 * p.d_m);
  const double n = 35.0, j = 0.63, rho = sea_level().density_kg_m3;
  const auto base = a.evaluate(2.0 * kPi * n, j * n * p.d_m, sea_level());
  ASSERT_GT(base.thrust_N, 0.0);
  // Same J, twice the speed: 4 T, 8 P.
  const auto fast = a.evaluate(2.0 * kPi * 2.0 * n, j * 2.0 * n * p.d_m, sea_level());
  EXPECT_NEAR(fast.thrust_N / base.thrust_N, 4.0, 1e-12);
  EXPECT_NEAR(fast.power_W / base.power_W, 8.0, 1e-12);
  // Same J, 1.5 D: 1.5^4 T, 1.5^5 P.
  const auto big = b.evaluate(2.0 * kPi * n, j * n * 1.5 * p.d_m, sea_level());
  EXPECT_NEAR(big.thrust_N / base.thrust_N, std::pow(1.5, 4), 1e-12);
  EXPECT_NEAR(big.power_W / base.power_W, std::pow(1.5, 5), 1e-12);
  // Density: linear.
  const fdm::AtmosphereState high = fdm::Atmosphere().at_geometric(3000.0);
  const auto thin = a.evaluate(2.0 * kPi * n, j * n * p.d_m, high);
  EXPECT_NEAR(thin.thrust_N / base.thrust_N, high.density_kg_m3 / rho, 1e-12);
  EXPECT_NEAR(thin.power_W / base.power_W, high.density_kg_m3 / rho, 1e-12);
}

TEST(Propeller, TorqueIsPowerOverTwoPiN) {
  const FixedPitchPropeller prop = Prop75().with_mach();
  for (double rpm : {300.0, 1200.0, 2400.0, 3000.0})
    for (double v : {0.0, 20.0, 50.0, 70.0}) {
      const double n = rpm / 60.0;
      const auto o = prop.evaluate(rad_s(rpm), v, sea_level());
      EXPECT_NEAR(o.torque_Nm, o.power_W / (2.0 * kPi * n), 1e-12 * std::abs(o.torque_Nm) + 1e-12) << rpm << " " << v;
    }
}

TEST(Propeller, TipMachFactors) {
  const Prop75 p;
  const FixedPitchPropeller with = p.with_mach(), without = p.without_mach();
  const double rpm = 2700.0, n = rpm / 60.0;
  // A cold, thin-air speed of sound puts the static tip Mach at 0.95 and 1.05 (CT_MACH 0.9 and 0.8,
  // CP_MACH 1.4 and 1.8 by the tables).
  for (const auto& [mach, kt, kp] : {std::tuple{0.95, 0.9, 1.4}, std::tuple{1.05, 0.8, 1.8}}) {
    fdm::AtmosphereState air = sea_level();
    air.speed_of_sound_mps = kPi * n * p.d_m / mach;
    const auto a = with.evaluate(rad_s(rpm), 0.0, air), b = without.evaluate(rad_s(rpm), 0.0, air);
    EXPECT_NEAR(a.tip_mach, mach, 1e-12);
    EXPECT_NEAR(a.thrust_N / b.thrust_N, kt, 1e-12);
    EXPECT_NEAR(a.power_W / b.power_W, kp, 1e-12);
  }
  // The C172 at 2700 rpm on an ISA day: tip Mach 0.79, below the tables' 0.85: no correction.
  const auto a = with.evaluate(rad_s(rpm), 0.0, sea_level()), b = without.evaluate(rad_s(rpm), 0.0, sea_level());
  EXPECT_LT(a.tip_mach, 0.85);
  EXPECT_EQ(a.thrust_N, b.thrust_N);
  EXPECT_EQ(a.power_W, b.power_W);
}

TEST(Propeller, RobustAtZeroSpeedAndBeyondTheTables) {
  const Prop75 p;
  const FixedPitchPropeller prop = p.with_mach();
  for (double v : {0.0, 30.0, -10.0}) {
    for (double omega : {0.0, -5.0, std::numeric_limits<double>::quiet_NaN()}) {
      const auto o = prop.evaluate(omega, v, sea_level());
      EXPECT_EQ(o.thrust_N, 0.0);
      EXPECT_EQ(o.power_W, 0.0);
      EXPECT_EQ(o.torque_Nm, 0.0);
    }
  }
  // n -> 0 in a 60 m/s flow: J -> infinity, clamped to C_T(5) = -0.073: thrust -> 0 as n^2, finite.
  double last = -1e300;
  for (double rpm : {100.0, 10.0, 1.0, 1e-3, 1e-9}) {
    const auto o = prop.evaluate(rad_s(rpm), 60.0, sea_level());
    ASSERT_TRUE(std::isfinite(o.thrust_N) && std::isfinite(o.power_W) && std::isfinite(o.torque_Nm)) << rpm;
    EXPECT_LT(o.thrust_N, 0.0);
    EXPECT_GT(o.thrust_N, last);
    last = o.thrust_N;
    const double n = rpm / 60.0;
    EXPECT_NEAR(ct_of(o, sea_level().density_kg_m3, n, p.d_m), p.ct.y.back(), 1e-12);
  }
  // Negative J (flow from behind) takes the static coefficients.
  const double n = 40.0;
  const auto back = prop.evaluate(2.0 * kPi * n, -15.0, sea_level()), stat = prop.evaluate(2.0 * kPi * n, 0.0, sea_level());
  EXPECT_NEAR(back.thrust_N / stat.thrust_N, 1.0, 1e-3);  // the tip Mach differs a little; both < 0.85
  EXPECT_NEAR(ct_of(back, sea_level().density_kg_m3, n, p.d_m), p.ct.y.front(), 1e-12);
  EXPECT_THROW(FixedPitchPropeller(0.0, table(p.ct), table(p.cp)), std::invalid_argument);
}

using flightsim::test::bisect;

// refdata README, DERIVED: C_P(0) = 0.066 absorbing 160 hp at sea level turns at about 2330 rpm.
TEST(Propeller, ReadmeStaticRpmAt160Hp) {
  const FixedPitchPropeller prop = Prop75().with_mach();
  const double rpm = bisect([&](double r) { return prop.evaluate(rad_s(r), 0.0, sea_level()).power_W - 160.0 * kHp_W; },
                            1000.0, 3500.0);
  EXPECT_NEAR(rpm, 2330.0, 10.0);  // "about 2330": the README's three figures
}

// The Cessna issue: static full-throttle rpm on the ground 2250-2400, with the IO-320 at full throttle,
// ISA sea level, mixture set for best power.
TEST(PropellerWithPistonEngine, StaticFullThrottleRpm) {
  const FixedPitchPropeller prop = Prop75().with_mach();
  const fdm::PistonEngineParameters ep = flightsim::test::io320_parameters();
  const fdm::PistonEngine engine(ep);
  fdm::PistonEngineInputs in;
  in.throttle = 1.0;
  in.mixture = fdm::PistonEngine::best_power_mixture(sea_level().density_kg_m3);
  in.running = true;
  const double rpm = bisect(
      [&](double r) {
        return engine.evaluate(in, rad_s(r), sea_level()).shaft_torque_Nm - prop.evaluate(rad_s(r), 0.0, sea_level()).torque_Nm;
      },
      1000.0, 3000.0);
  RecordProperty("static_rpm", std::to_string(rpm));
  std::printf("static full-throttle rpm: %.1f\n", rpm);
  EXPECT_GE(rpm, 2250.0);
  EXPECT_LE(rpm, 2400.0);
}

}  // namespace
