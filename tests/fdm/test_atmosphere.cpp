// US Standard Atmosphere 1976 (fdm/atmosphere.h) against the published tables in
// ../shared/refdata/atmosphere, plus continuity, altitude conversion and non-standard days.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "fdm/atmosphere.h"
#include "support/refdata.h"

namespace {

using fdm::Atmosphere;
using fdm::AtmosphereState;
using flightsim::test::CsvTable;
using flightsim::test::refdata_dir;

// Tolerances of refdata/README.md (US76 below 80 km geopotential).
constexpr double kTolT_K = 0.01;
constexpr double kTolRelP = 1e-4;
constexpr double kTolRelRho = 1e-4;
constexpr double kTolA_mps = 0.01;
constexpr double kTolRelMu = 2e-4;

double rel(double got, double want) { return std::abs(got - want) / std::abs(want); }

// In the ICAO table every row is printed at one exact altitude (either Z or H is a round
// number) and the other altitude column is rounded to the nearest metre. Evaluating the model
// at the rounded column therefore looks up a point up to 0.5 m away from the tabulated one.
// That known input error is propagated to the outputs with the local derivatives of the standard
// (|dT/dH| <= 6.5e-3 K/m; |dln p/dH| = g0 M0 / (R* T) = 1 / scale height) and added to the
// README tolerance for the rounded column only; the exact column gets the bare README tolerance.
struct Extra {
  double T_K = 0.0, rel_p = 0.0, rel_rho = 0.0, a_mps = 0.0, rel_mu = 0.0;
};

Extra altitude_rounding_allowance(const AtmosphereState& s, double dh_m) {
  constexpr double kMaxLapse = 6.5e-3;                             // K/m, steepest US76 gradient
  constexpr double kGMR = 9.80665 * 28.9644 / 8314.32;              // K/m, US76 constants
  const double dT = kMaxLapse * dh_m;
  Extra e;
  e.T_K = dT;
  e.rel_p = kGMR / s.temperature_K * dh_m;
  e.rel_rho = e.rel_p + dT / s.temperature_K;
  e.a_mps = 0.5 * s.speed_of_sound_mps * dT / s.temperature_K;
  e.rel_mu = 1.5 * dT / s.temperature_K;  // mu ~ T^(3/2)/(T+S): |dln mu/dln T| < 1.5
  return e;
}

void expect_row(const CsvTable& t, std::size_t i, const AtmosphereState& s, const Extra& x, const std::string& where) {
  SCOPED_TRACE(where);
  EXPECT_NEAR(s.temperature_K, t.number(i, "T_K"), kTolT_K + x.T_K);
  EXPECT_LE(rel(s.pressure_Pa, t.number(i, "p_Pa")), kTolRelP + x.rel_p) << s.pressure_Pa;
  EXPECT_LE(rel(s.density_kg_m3, t.number(i, "rho_kg_m3")), kTolRelRho + x.rel_rho) << s.density_kg_m3;
  EXPECT_NEAR(s.speed_of_sound_mps, t.number(i, "a_m_s"), kTolA_mps + x.a_mps);
  EXPECT_LE(rel(s.dynamic_viscosity_Pa_s, t.number(i, "mu_Pa_s")), kTolRelMu + x.rel_mu) << s.dynamic_viscosity_Pa_s;
  // nu = mu / rho: its tolerance is the sum of theirs.
  EXPECT_LE(rel(s.kinematic_viscosity_m2_s, t.number(i, "nu_m2_s")), kTolRelMu + kTolRelRho + x.rel_mu + x.rel_rho)
      << s.kinematic_viscosity_m2_s;
}

TEST(AtmosphereUS76, IcaoTabulatedRowsAtGeometricAndGeopotentialAltitude) {
  const CsvTable t = CsvTable::read(refdata_dir() / "atmosphere" / "ussa1976_icao_tabulated_rows.csv");
  ASSERT_EQ(t.rows(), 21u);
  const Atmosphere atm;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    const double z = t.number(i, "Z_geometric_m");
    const double h = t.number(i, "H_geopotential_m");
    // Every row lies inside the model's range (-5 km .. 86 km geometric): none is skipped.
    ASSERT_GE(z, Atmosphere::kMinAltitude_m - 5.0);
    ASSERT_LE(z, Atmosphere::kMaxGeometricAltitude_m);
    // Each row was tabulated at a round altitude (a multiple of 500 m geometric, or else a multiple
    // of 1000 m' geopotential) and the other column is that altitude converted and rounded to 1 m.
    const bool z_exact = std::fmod(z, 500.0) == 0.0;
    // The error of the rounded column, from the exact one through our conversion...
    const double dh = std::abs(Atmosphere::geopotential_from_geometric(z) - h);  // if Z is exact
    const double dz = std::abs(Atmosphere::geometric_from_geopotential(h) - z);  // if H is exact
    // ...must be a rounding to the nearest metre (this checks the conversion against the table).
    EXPECT_LE(z_exact ? dh : dz, 0.5 + 1e-6) << "row " << i;

    const AtmosphereState sz = atm.at_geometric(z);
    const AtmosphereState sh = atm.at_geopotential(h);
    expect_row(t, i, sz, z_exact ? Extra{} : altitude_rounding_allowance(sz, dz), "geometric Z = " + std::to_string(z));
    expect_row(t, i, sh, z_exact ? altitude_rounding_allowance(sh, dh) : Extra{}, "geopotential H = " + std::to_string(h));
  }
}

// The 0-13 km handbook rows carry 4-5 significant figures. A printed value is within half a unit
// of its last digit of the standard; the model agrees with the standard to the README tolerance.
// So the bound is half a unit of the last printed digit plus the README tolerance.
TEST(AtmosphereUS76, HandbookRowsEveryKilometre) {
  const CsvTable t = CsvTable::read(refdata_dir() / "atmosphere" / "ussa1976_1km_0-13km_handbook.csv");
  ASSERT_EQ(t.rows(), 14u);
  const Atmosphere atm;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    const double z = t.number(i, "Z_m");
    SCOPED_TRACE("Z = " + std::to_string(z));
    EXPECT_NEAR(Atmosphere::geopotential_from_geometric(z), t.number(i, "H_m"), 0.5);  // H printed to 1 m
    const AtmosphereState s = atm.at_geometric(z);
    EXPECT_NEAR(s.temperature_K, t.number(i, "T_K"), 0.005 + kTolT_K);                 // 0.01 K printed
    const double p_bar = t.number(i, "p_bar");
    EXPECT_NEAR(s.pressure_Pa, p_bar * 1e5, 0.5e-4 * 1e5 + kTolRelP * p_bar * 1e5);    // 1e-4 bar printed
    const double rho = t.number(i, "rho_kg_m3");
    // Erratum in this reprint: at 13 km it prints 0.2667, but US76 Table I has 0.26660 (and the
    // reprint's own p = 0.1658 bar and T = 216.65 K give 0.2666 by the gas law). A printing
    // error of one unit in the last digit, so that one cell is allowed one unit instead of half.
    const double rho_rounding = z == 13000.0 ? 1.0e-4 : 0.5e-4;
    EXPECT_NEAR(s.density_kg_m3, rho, rho_rounding + kTolRelRho * rho);                 // 1e-4 kg/m3 printed
    EXPECT_NEAR(s.speed_of_sound_mps, t.number(i, "a_m_s"), 0.05 + kTolA_mps);          // 0.1 m/s printed
  }
}

// Standard-day sea level is the definition of the standard: these are its defining constants.
TEST(AtmosphereUS76, SeaLevelDefiningValues) {
  const AtmosphereState s = Atmosphere().at_geopotential(0.0);
  EXPECT_DOUBLE_EQ(s.temperature_K, 288.15);
  EXPECT_DOUBLE_EQ(s.pressure_Pa, 101325.0);
  // rho0 = 1.225 kg/m3 and a0 = 340.294 m/s are printed to 4 and 6 figures in the standard.
  EXPECT_NEAR(s.density_kg_m3, 1.225, 0.0005);
  EXPECT_NEAR(s.speed_of_sound_mps, 340.294, 0.0005);
}

// T and p are continuous at the layer boundaries. Probing 1e-6 m either side: the profile itself
// changes by at most |dT/dH| * 2e-6 m ~ 6e-9 K (2e-11 relative) and p by 2e-6 m / scale height
// ~ 3e-10 relative, both well below the 1e-9 bound; a mismatched layer base would be far above it.
TEST(AtmosphereUS76, ContinuousAcrossLayerBoundaries) {
  const Atmosphere atm;
  constexpr std::array<double, 6> kBoundaries_m{11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0};
  constexpr double kProbe_m = 1e-6;
  for (const double hb : kBoundaries_m) {
    SCOPED_TRACE("H = " + std::to_string(hb));
    const AtmosphereState below = atm.at_geopotential(hb - kProbe_m);
    const AtmosphereState at = atm.at_geopotential(hb);
    const AtmosphereState above = atm.at_geopotential(hb + kProbe_m);
    EXPECT_LT(rel(above.temperature_K, below.temperature_K), 1e-9);
    EXPECT_LT(rel(above.pressure_Pa, below.pressure_Pa), 1e-9);
    EXPECT_LT(rel(at.temperature_K, below.temperature_K), 1e-9);
    EXPECT_LT(rel(at.pressure_Pa, below.pressure_Pa), 1e-9);
    EXPECT_LT(above.pressure_Pa, below.pressure_Pa);  // pressure decreases with height
  }
}

// Pressure must decrease strictly and temperature stay within the standard's range everywhere.
TEST(AtmosphereUS76, PressureDecreasesMonotonically) {
  const Atmosphere atm;
  double last_p = atm.at_geometric(-5000.0).pressure_Pa;
  for (double z = -4990.0; z <= 86000.0; z += 10.0) {
    const AtmosphereState s = atm.at_geometric(z);
    ASSERT_LT(s.pressure_Pa, last_p) << z;
    ASSERT_GE(s.temperature_K, 186.8) << z;  // 186.87 K at 84.852 km is the minimum of US76
    ASSERT_LE(s.temperature_K, 320.7) << z;  // 320.68 K at -5 km is the maximum in range
    last_p = s.pressure_Pa;
  }
}

// H = r0 Z / (r0 + Z) and back. Both are a handful of floating-point operations on numbers of
// order r0, so the round trip is exact to a few ulps of r0 (~1e-9 m); 1e-8 m leaves margin.
TEST(AtmosphereUS76, GeometricGeopotentialRoundTrip) {
  for (double z = -5000.0; z <= 86000.0; z += 250.0) {
    const double h = Atmosphere::geopotential_from_geometric(z);
    EXPECT_NEAR(Atmosphere::geometric_from_geopotential(h), z, 1e-8) << z;
    // H = Z r0 / (r0 + Z): |H| < |Z| above sea level (gravity weakens), |H| > |Z| below it,
    // so H < Z on both sides.
    if (z != 0.0) {
      EXPECT_LT(h, z);
    }
    // Independent evaluation of the definition with r0 = 6356.766 km (US76 eq. 18).
    EXPECT_NEAR(h, 6356766.0 * z / (6356766.0 + z), 1e-8) << z;
  }
  EXPECT_DOUBLE_EQ(Atmosphere::geopotential_from_geometric(0.0), 0.0);
  // The tropopause: H = 11 000 m' is Z = 11 019.05 m (US76 Table I prints 11 019).
  EXPECT_NEAR(Atmosphere::geometric_from_geopotential(11000.0), 11019.0, 0.5);
  // And the top of the model: Z = 86 km is H = 84 852 m'.
  EXPECT_NEAR(Atmosphere::geopotential_from_geometric(86000.0), 84852.0, 0.5);
}

// A hot day (ISA + 15 K): T is offset everywhere, pressure is that of the standard day at the
// same geopotential height, density follows the gas law, speed of sound goes with sqrt(T).
// These are pure algebraic relations evaluated in double precision: 1e-12 relative.
TEST(AtmosphereUS76, NonStandardDayOffset) {
  const Atmosphere std_day;
  const Atmosphere hot(15.0);
  EXPECT_EQ(hot.isa_offset_K(), 15.0);
  constexpr double kR = 8314.32 / 28.9644;  // J/(kg K), specific gas constant of US76 air
  for (double h = -5000.0; h <= 84000.0; h += 1000.0) {
    SCOPED_TRACE("H = " + std::to_string(h));
    const AtmosphereState s0 = std_day.at_geopotential(h);
    const AtmosphereState s1 = hot.at_geopotential(h);
    EXPECT_NEAR(s1.temperature_K, s0.temperature_K + 15.0, 1e-9);
    EXPECT_LE(rel(s1.pressure_Pa, s0.pressure_Pa), 1e-14);
    EXPECT_LE(rel(s1.density_kg_m3, s1.pressure_Pa / (kR * s1.temperature_K)), 1e-12);
    EXPECT_LE(rel(s1.density_kg_m3 / s0.density_kg_m3, s0.temperature_K / s1.temperature_K), 1e-12);
    EXPECT_LE(rel(s1.speed_of_sound_mps / s0.speed_of_sound_mps, std::sqrt(s1.temperature_K / s0.temperature_K)),
              1e-12);
    EXPECT_LE(rel(s1.speed_of_sound_mps, std::sqrt(1.4 * kR * s1.temperature_K)), 1e-12);
    // Sutherland's law (2.43) at the hot-day temperature, and nu = mu / rho (2.44).
    const double T = s1.temperature_K;
    EXPECT_LE(rel(s1.dynamic_viscosity_Pa_s, 1.458e-6 * T * std::sqrt(T) / (T + 110.4)), 1e-12);
    EXPECT_LE(rel(s1.kinematic_viscosity_m2_s, s1.dynamic_viscosity_Pa_s / s1.density_kg_m3), 1e-12);
  }
  // Cold day too: ISA - 20 K.
  const AtmosphereState c = Atmosphere(-20.0).at_geometric(3000.0);
  EXPECT_NEAR(c.temperature_K, std_day.at_geometric(3000.0).temperature_K - 20.0, 1e-9);
  EXPECT_LE(rel(c.pressure_Pa, std_day.at_geometric(3000.0).pressure_Pa), 1e-14);
}

// Above the model's top (86 km geometric) the 86 km values are held, as documented.
TEST(AtmosphereUS76, HoldsTopValuesAbove86km) {
  const Atmosphere atm;
  const AtmosphereState top = atm.at_geometric(86000.0);
  const AtmosphereState high = atm.at_geometric(120000.0);
  EXPECT_EQ(high.pressure_Pa, top.pressure_Pa);
  EXPECT_EQ(high.temperature_K, top.temperature_K);
  const AtmosphereState high_h = atm.at_geopotential(100000.0);
  EXPECT_EQ(high_h.pressure_Pa, top.pressure_Pa);
  // US76 Table I at 86 km: T = 186.87 K (kinetic; the molecular-scale 186.946 K is what the
  // seven-layer model gives, 0.08 K higher because M/M0 = 0.99960 there), p = 0.37338 Pa.
  EXPECT_NEAR(top.pressure_Pa, 0.37338, 0.37338 * 1e-4);
  EXPECT_NEAR(top.temperature_K, 186.946, 0.01);
}

}  // namespace
