// The air data the instruments are driven by: pressure altitude and calibrated airspeed from the
// pitot-static pressures, and the specific force the ball and the g-meter feel.
#include <gtest/gtest.h>

#include <cmath>

#include "fdm/atmosphere.h"
#include "fdm/instruments.h"
#include "fdm/simulation.h"

namespace {

constexpr double kA0 = fdm::Atmosphere::kSeaLevelSpeedOfSound_mps;

TEST(Instruments, PressureAltitudeInvertsTheStandardAtmosphere) {
  // Every layer, both kinds (lapse and isothermal): the standard-day pressure at geopotential H
  // must give back H. Pure algebra in double precision: 1e-6 m over 80 km.
  const fdm::Atmosphere standard;
  for (double h = -4000.0; h <= 84000.0; h += 250.0)
    EXPECT_NEAR(fdm::Atmosphere::pressure_altitude_m(standard.at_geopotential(h).pressure_Pa), h, 1e-6) << h;
}

TEST(Instruments, PressureAltitudeIgnoresTemperature) {
  // On a hot day the pressure at a geopotential altitude is the standard one (docs/file-formats):
  // the altimeter set to 1013.25 hPa reads the geopotential altitude.
  const fdm::Atmosphere hot(20.0);
  EXPECT_NEAR(fdm::Atmosphere::pressure_altitude_m(hot.at_geopotential(3000.0).pressure_Pa), 3000.0, 1e-6);
}

TEST(Instruments, CalibratedAirspeedAtSeaLevelIsTheTrueAirspeed) {
  // At sea-level standard pressure the impact pressure of Mach M maps back to the same M: CAS =
  // M a0 exactly (to rounding), on both sides of Mach 1.
  for (double m : {0.05, 0.3, 0.8, 0.99, 1.0, 1.01, 1.5, 2.5})
    EXPECT_NEAR(fdm::calibrated_airspeed_mps(m, fdm::Atmosphere::kSeaLevelPressure_Pa), m * kA0, 1e-9 * kA0) << m;
}

TEST(Instruments, CalibratedAirspeedIsContinuousThroughMachOne) {
  // The subsonic isentropic relation and Rayleigh's pitot formula meet at Mach 1.
  const double p = 30000.0;
  const double below = fdm::calibrated_airspeed_mps(1.0 - 1e-9, p);
  const double above = fdm::calibrated_airspeed_mps(1.0 + 1e-9, p);
  EXPECT_NEAR(below, above, 1e-6);
}

TEST(Instruments, AtLowMachCalibratedAirspeedIsTheEquivalentAirspeed) {
  // Incompressible limit: q_c -> 1/2 rho V^2, so CAS -> EAS = TAS sqrt(rho / rho0). At Mach 0.15
  // the compressibility terms are of order M^2 / 4 ~ 0.6 % of q_c and they nearly cancel between
  // altitude and sea level: CAS and EAS agree to 0.2 %.
  const fdm::Atmosphere std_day;
  for (double z : {1000.0, 3000.0, 6000.0}) {
    const auto s = std_day.at_geometric(z);
    const double tas = 0.15 * s.speed_of_sound_mps;
    const double eas = tas * std::sqrt(s.density_kg_m3 / fdm::Atmosphere::kSeaLevelDensity_kg_m3);
    EXPECT_NEAR(fdm::calibrated_airspeed_mps(0.15, s.pressure_Pa) / eas, 1.0, 2e-3) << z;
  }
}

TEST(Instruments, FreeFallFeelsNoForceAndTheVerticalSpeedIsTheDescent) {
  // No aerodynamics: the specific force is zero (load factor 0, ball centred), whatever gravity does.
  fdm::MassElement e;
  e.name = "ball";
  e.mass_kg = 1.0;
  e.inertia_cm_kgm2 = fdm::inertia_tensor(0.1, 0.1, 0.1, 0, 0, 0);
  auto v = std::make_shared<const fdm::Vehicle>("ball", std::vector<fdm::MassElement>{e},
                                                std::vector<std::unique_ptr<fdm::ForceModel>>{});
  fdm::InitialConditions ic;
  ic.position.height_m = 1000.0;
  ic.vel_ned_mps = {30.0, 0.0, 5.0};
  fdm::Simulation sim(v, fdm::Environment{fdm::EarthModel::make(fdm::EarthKind::Wgs84Rotating), fdm::Atmosphere(0.0), {}},
                      ic, 0.01);
  for (int i = 0; i < 100; ++i) sim.step();
  const fdm::InstrumentData d = fdm::instrument_data(sim);
  EXPECT_EQ(d.load_factor, 0.0);
  EXPECT_EQ(d.slip_mps2, 0.0);
  EXPECT_DOUBLE_EQ(d.vertical_speed_mps, -sim.conditions().vel_ned_mps.z());
  EXPECT_LT(d.vertical_speed_mps, -5.0);  // it has been falling for a second
  EXPECT_NEAR(d.true_airspeed_mps, sim.conditions().tas_mps, 0.0);
}

}  // namespace
