// The Cessna 172P's climb above sea level against its handbook (issue 4): how fast the full-throttle
// rate of climb at 73 KIAS falls with altitude.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fdm/instruments.h"
#include "fdm/trim.h"
#include "fdm/units.h"
#include "fdm/vehicle_reader.h"
#include "support/refdata.h"

namespace {

constexpr double kFt = fdm::units::ft_m;
constexpr double kHandbookMass_kg = 2400.0 * fdm::units::lb_kg;

std::shared_ptr<const fdm::Vehicle> c172() {
  static const auto v = fdm::load_vehicle(std::string(FLIGHTSIM_DATA_DIR) + "/aircraft/c172/aircraft.xml");
  return v;
}

// Full throttle at 73 KCAS, ISA, clear of the ground; above sea level leaned for best power, as the
// handbook's climb figures above 3000 ft are flown (leaned for maximum rpm).
double climb_fpm(double altitude_ft) {
  fdm::Environment env;
  env.terrain = nullptr;
  const fdm::AtmosphereState air = env.atmosphere.at_geometric(altitude_ft * kFt);
  fdm::TrimTarget t;
  t.position.height_m = altitude_ft * kFt;
  t.tas_mps = fdm::true_airspeed_from_calibrated_mps(73.0 * fdm::units::kt_mps, air);
  t.throttle = 1.0;
  t.controls.mixture = altitude_ft == 0.0 ? 1.0 : c172()->best_power_mixture(air.density_kg_m3);
  const fdm::TrimResult r = fdm::trim(c172()->with_total_mass(kHandbookMass_kg), env, t);
  EXPECT_TRUE(r.converged) << altitude_ft << " ft: " << r.failure;
  return r.climb_mps / kFt * 60.0;
}

// Handbook (172P, 2400 lb, ISA): 700 ft/min at sea level and a service ceiling of 13,000 ft, where the
// climb is 100 ft/min by definition: 46 ft/min lost per 1000 ft. A normally aspirated aircraft's best
// climb falls nearly linearly with height (power about as the density, 1.132 sigma - 0.132, against a
// power required that grows slowly), so the least-squares slope of the climb from sea level to
// 10,000 ft is compared with that secant. The tolerance, 10 ft/min per 1000 ft (a fifth of it), is for
// the secant's straight line through a slightly curved climb and the handbook's rounding (the ceiling
// to 500 ft: 45-47 per 1000 ft). The level of the climb (700 +- 100 ft/min at sea level) is
// C172Handbook.RateOfClimbAt73Kias. Not met with the spec's engine, whose friction (2.217) is 55 % of
// P_max at 2400 rpm and does not fall with altitude: -76 ft/min per 1000 ft (601 ft/min at sea level,
// 136 at 6000 ft). With the engine sized from Gagg and Farrar it is -47 and passes, but that engine is
// not in yet (docs/validation.md, "Climb above sea level"): disabled, as the flaps-30 stall is.
TEST(C172Handbook, DISABLED_RateOfClimbFallsWithAltitudeAsTheHandbooks) {
  const std::vector<double> altitudes_ft{0.0, 2000.0, 4000.0, 6000.0, 8000.0, 10000.0};
  std::vector<double> climbs_fpm;
  for (double h : altitudes_ft) climbs_fpm.push_back(climb_fpm(h));
  double mean_h = 0.0, mean_c = 0.0;
  for (std::size_t i = 0; i < altitudes_ft.size(); ++i) mean_h += altitudes_ft[i], mean_c += climbs_fpm[i];
  mean_h /= altitudes_ft.size();
  mean_c /= altitudes_ft.size();
  double shh = 0.0, shc = 0.0;
  for (std::size_t i = 0; i < altitudes_ft.size(); ++i) {
    shh += (altitudes_ft[i] - mean_h) * (altitudes_ft[i] - mean_h);
    shc += (altitudes_ft[i] - mean_h) * (climbs_fpm[i] - mean_c);
  }
  const double slope_fpm_per_1000ft = shc / shh * 1000.0;
  const double handbook_fpm_per_1000ft = (100.0 - 700.0) / 13.0;
  for (std::size_t i = 0; i < altitudes_ft.size(); ++i)
    RecordProperty("climb_fpm_at_" + std::to_string(static_cast<int>(altitudes_ft[i])) + "ft",
                   std::to_string(climbs_fpm[i]));
  EXPECT_NEAR(slope_fpm_per_1000ft, handbook_fpm_per_1000ft, 10.0);
}

}  // namespace
