// Trim of the Cessna 172P: convergence over the envelope, steadiness of the trimmed state when it
// is flown, the limits that stop it, and the handbook's maximum level speed.
#include <algorithm>
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "fdm/file_error.h"
#include "fdm/instruments.h"
#include "fdm/piston_engine.h"
#include "fdm/scenario.h"
#include "fdm/trim.h"
#include "fdm/units.h"
#include "fdm/vehicle_reader.h"
#include "support/refdata.h"

namespace {

using fdm::units::kt_mps;
constexpr double kFt = fdm::units::ft_m;
constexpr double kHandbookMass_kg = 2400.0 * fdm::units::lb_kg;  // C172P maximum weight, the POH's figures

std::shared_ptr<const fdm::Vehicle> c172() {
  static const auto v = fdm::load_vehicle(std::string(FLIGHTSIM_DATA_DIR) + "/aircraft/c172/aircraft.xml");
  return v;
}

// Clear of the ground: the trim is about the air (the gear would stand on a runway at height 0).
fdm::Environment in_the_air() {
  fdm::Environment env;
  env.terrain = nullptr;
  return env;
}

struct Case {
  double cas_kt, altitude_ft, flaps_deg, turn_rate_dps;
  enum Mode { Level, Glide, FullThrottleClimb } mode;
};

fdm::TrimTarget target_of(const Case& c, const fdm::Environment& env, const fdm::Vehicle& v) {
  fdm::TrimTarget t;
  t.position.height_m = c.altitude_ft * kFt;
  t.tas_mps = fdm::true_airspeed_from_calibrated_mps(c.cas_kt * kt_mps, env.atmosphere.at_geometric(t.position.height_m));
  t.turn_rate_rps = c.turn_rate_dps * fdm::units::deg_rad;
  t.controls.flaps = c.flaps_deg * fdm::units::deg_rad / v.flap_travel_rad();
  // Leaned for best power, as the handbook's figures above 3000 ft assume (full rich at 12,000 ft
  // is so rich that the engine loses most of its power).
  t.controls.mixture = v.best_power_mixture(env.atmosphere.at_geometric(t.position.height_m).density_kg_m3);
  if (c.mode == Case::Level) t.climb_mps = 0.0;
  if (c.mode == Case::Glide) t.throttle = 0.0;
  if (c.mode == Case::FullThrottleClimb) t.throttle = 1.0;
  return t;
}

std::string describe(const Case& c) {
  return std::to_string(c.cas_kt) + " KCAS, " + std::to_string(c.altitude_ft) + " ft, flaps " +
         std::to_string(c.flaps_deg) + ", turn " + std::to_string(c.turn_rate_dps) + " deg/s, mode " +
         std::to_string(static_cast<int>(c.mode));
}

// A trimmed state flown for 10 s keeps its airspeed and rate of climb. The trim's residual
// accelerations are below 1e-7 m/s^2; what the flight adds is the growth of the aircraft's slow
// modes from that start (the spiral and phugoid take tens of seconds to double), so 0.2 m/s of
// airspeed and 0.3 m/s of climb in 10 s are generous for a good trim and far below what a wrong
// one drifts (an elevator 1 % off changes the airspeed by metres per second in 10 s).
void expect_steady(const fdm::Vehicle& v, const fdm::Environment& env, const fdm::TrimResult& t, const std::string& what) {
  // In a climb or descent the air changes: fly at most 20 m of height (0.2 % density) or 10 s.
  const double duration_s = std::min(10.0, 20.0 / std::max(std::abs(t.climb_mps), 1e-3));
  fdm::Simulation sim(std::make_shared<const fdm::Vehicle>(v), env, t.initial, 0.005);
  for (int i = 0; i < static_cast<int>(duration_s / 0.005); ++i) sim.step(t.controls);
  const fdm::FlightConditions c = sim.conditions();
  EXPECT_NEAR(c.tas_mps, t.tas_mps, 0.2) << what;
  EXPECT_NEAR(-c.vel_ned_mps.z(), t.climb_mps, 0.3) << what;
}

// The envelope of the issue: stall + 5 kt to V_NE (158 KIAS), sea level to 12,000 ft, flaps 0 to
// 30 deg (up to V_FE = 85 KIAS), level, gliding, climbing and turning at 15 deg/s. Our flaps-up
// 1-g stall is 55 KCAS (docs/validation.md), so the slowest point is 60 KCAS. Level flight is
// asked only where the engine can hold it; a turn at 15 deg/s needs 40 deg of bank at 60 kt and
// an accelerated stall speed of 63 kt, so turns start at 80 kt; at 15 deg/s (47 deg of bank at
// 80 kt, 1.47 g) full power no longer holds the height at 2400 lb, so those turns are flown at a
// given power (full or idle) and descend, and the level turn is a 6 deg/s one.
TEST(Trim, ConvergesOverTheEnvelope) {
  const fdm::Environment env = in_the_air();
  const fdm::Vehicle v = c172()->with_total_mass(kHandbookMass_kg);
  const Case cases[] = {
      {60, 0, 0, 0, Case::Level},          {60, 0, 0, 0, Case::Glide},         {60, 0, 30, 0, Case::Level},
      {60, 0, 30, 0, Case::Glide},         {73, 0, 0, 0, Case::FullThrottleClimb}, {85, 0, 30, 0, Case::Glide},
      {100, 0, 0, 0, Case::Level},         {158, 0, 0, 0, Case::Glide},        {158, 12000, 0, 0, Case::Glide},
      {70, 6000, 0, 0, Case::Level},       {65, 12000, 0, 0, Case::FullThrottleClimb}, {90, 12000, 0, 0, Case::Glide},
      {80, 0, 0, 15, Case::FullThrottleClimb}, {90, 0, 0, 6, Case::Level},  {80, 0, 0, 15, Case::Glide},        {100, 6000, 0, 15, Case::Glide},
      {158, 0, 0, 15, Case::Glide},        {80, 0, 0, -15, Case::FullThrottleClimb},
  };
  for (const Case& c : cases) {
    const fdm::TrimResult t = fdm::trim(v, env, target_of(c, env, v));
    ASSERT_TRUE(t.converged) << describe(c) << ": " << t.failure;
    EXPECT_LT(t.max_residual, 1e-7) << describe(c);
    // Coordinated: the ball is centred, so in a turn the bank follows tan(phi) = V psi_dot / g
    // (Stevens & Lewis 3.6-5 with beta ~ 0), to within the flight path's small tilt.
    if (c.turn_rate_dps != 0.0 && c.mode == Case::Level) {
      const double expected = std::atan(t.tas_mps * c.turn_rate_dps * fdm::units::deg_rad / 9.80665);
      EXPECT_NEAR(t.attitude.roll_rad, expected, 0.02) << describe(c);
    }
    if (c.turn_rate_dps == 0.0) {
      EXPECT_NEAR(t.attitude.roll_rad, 0.0, 0.01) << describe(c);
    }
    expect_steady(v, env, t, describe(c));
  }
}

// The unknown airspeed (throttle and climb given) and the given one agree.
TEST(Trim, TheFlapTravelIsTheFiles) { EXPECT_NEAR(c172()->flap_travel_rad(), 30.0 * fdm::units::deg_rad, 1e-12); }

TEST(Trim, SolvesForTheAirspeedAtAGivenPower) {
  const fdm::Environment env = in_the_air();
  fdm::TrimTarget t;
  t.position.height_m = 1000.0;
  t.tas_mps = 50.0;
  t.climb_mps = 0.0;
  const fdm::TrimResult by_speed = fdm::trim(*c172(), env, t);
  ASSERT_TRUE(by_speed.converged) << by_speed.failure;
  t.tas_mps.reset();
  t.throttle = by_speed.controls.throttle;
  const fdm::TrimResult by_power = fdm::trim(*c172(), env, t);
  ASSERT_TRUE(by_power.converged) << by_power.failure;
  EXPECT_NEAR(by_power.tas_mps, 50.0, 1e-4);  // the solution is a root of the same equations
  EXPECT_NEAR(by_power.controls.pitch, by_speed.controls.pitch, 1e-5);
}

// No steady flight below the stall, or with more climb than the engine gives: not converged, and
// the failure names the limit.
TEST(Trim, ReportsWhatStopsIt) {
  const fdm::Environment env = in_the_air();
  fdm::TrimTarget slow;
  slow.tas_mps = 40.0 * kt_mps;
  slow.climb_mps = 0.0;
  const fdm::TrimResult too_slow = fdm::trim(*c172(), env, slow);
  EXPECT_FALSE(too_slow.converged);
  EXPECT_NE(too_slow.failure.find("no steady flight"), std::string::npos) << too_slow.failure;

  fdm::TrimTarget steep;
  steep.tas_mps = 70.0 * kt_mps;
  steep.climb_mps = 10.0;  // 2000 ft/min: three times what 160 hp gives
  const fdm::TrimResult too_steep = fdm::trim(*c172(), env, steep);
  EXPECT_FALSE(too_steep.converged);
  EXPECT_NE(too_steep.failure.find("throttle at its upper limit"), std::string::npos) << too_steep.failure;

  fdm::TrimTarget three;
  three.tas_mps = 50.0;
  three.climb_mps = 0.0;
  three.throttle = 0.5;
  EXPECT_THROW(fdm::trim(*c172(), env, three), std::invalid_argument);
}

// Handbook: maximum level speed at full throttle, 2400 lb, sea level ISA: 120-126 KTAS (C172P
// POH section 5; the range spans the 172P and 172R figures).
TEST(C172Handbook, MaximumLevelSpeed) {
  const fdm::Environment env = in_the_air();
  fdm::TrimTarget t;
  t.throttle = 1.0;
  t.climb_mps = 0.0;
  t.tas_guess_mps = 65.0;
  const fdm::TrimResult r = fdm::trim(c172()->with_total_mass(kHandbookMass_kg), env, t);
  ASSERT_TRUE(r.converged) << r.failure;
  EXPECT_GE(r.tas_mps / kt_mps, 120.0);
  EXPECT_LE(r.tas_mps / kt_mps, 126.0);
}

// Handbook: rate of climb at 73 KIAS, full throttle, full rich, 2400 lb, sea level ISA: 700 ft/min
// (C172P POH section 5, maximum rate of climb); the band is +- 100 ft/min.
TEST(C172Handbook, RateOfClimbAt73Kias) {
  const fdm::Environment env = in_the_air();
  fdm::TrimTarget t;
  t.throttle = 1.0;
  t.tas_mps = 73.0 * kt_mps;  // calibrated = true at sea level ISA
  t.controls.mixture = 1.0;
  const fdm::TrimResult r = fdm::trim(c172()->with_total_mass(kHandbookMass_kg), env, t);
  ASSERT_TRUE(r.converged) << r.failure;
  EXPECT_NEAR(r.climb_mps / kFt * 60.0, 700.0, 100.0);
}

}  // namespace

namespace {

// A scenario that starts trimmed flies on hands off: after two minutes at 100 KCAS the height is
// within 5 m and the airspeed within 0.5 m/s of the start (a 1 % elevator error would give a
// phugoid of tens of metres), and the heading within 0.5 deg (the spiral mode's slow drift).
TEST(TrimmedStart, AScenarioStartsTrimmedAndFliesOnHandsOff) {
  const fdm::Scenario sc = fdm::load_scenario(std::string(FLIGHTSIM_DATA_DIR) + "/scenarios/c172/cruise.xml");
  ASSERT_TRUE(sc.initial.in_flight);
  EXPECT_GT(sc.controls.throttle, 0.2);
  EXPECT_LT(sc.controls.throttle, 1.0);
  std::vector<fdm::TrajectoryPoint> points;
  fdm::run_scenario(sc, c172(), [&](const fdm::TrajectoryPoint& p) { points.push_back(p); });
  ASSERT_EQ(points.size(), 121u);
  const fdm::TrajectoryPoint& first = points.front();
  for (const auto& p : points) {
    EXPECT_NEAR(p.altitude_m, first.altitude_m, 5.0) << "t = " << p.time_s;
    EXPECT_NEAR(p.tas_mps, first.tas_mps, 0.5) << "t = " << p.time_s;
    EXPECT_NEAR(p.heading_deg, first.heading_deg, 0.5) << "t = " << p.time_s;
    // The cockpit columns: 100 KCAS as asked (the trim solved for it: 1e-6 m/s), engine at cruise
    // rpm, in the air.
    EXPECT_NEAR(p.cas_mps, 100.0 * kt_mps, 0.5) << "t = " << p.time_s;
    EXPECT_GT(p.engine_rpm, 2000.0);
    EXPECT_EQ(p.on_ground, 0.0);
  }
  EXPECT_NEAR(first.cas_mps, 100.0 * kt_mps, 1e-6);
  EXPECT_LT(points.back().fuel_kg, first.fuel_kg);  // two minutes of cruise burn about 0.5 kg
  EXPECT_GT(points.back().fuel_kg, first.fuel_kg - 2.0);
}

std::string trimmed_scenario(const std::string& start) {
  return "<scenario name=\"t\"><vehicle file=\"" + std::string(FLIGHTSIM_DATA_DIR) +
         "/aircraft/c172/aircraft.xml\"/><earth model=\"wgs84_rotating\"/><trimmed_start>"
         "<latitude>0</latitude><longitude>0</longitude><altitude unit=\"ft\">3000</altitude>" +
         start + "</trimmed_start><run><duration>1</duration><step>0.01</step><output_interval>1</output_interval></run></scenario>";
}

TEST(TrimmedStart, BadStartsAreNamed) {
  try {
    fdm::parse_scenario(trimmed_scenario("<calibrated_airspeed unit=\"kt\">90</calibrated_airspeed>"), "one.xml");
    FAIL() << "accepted a start with only an airspeed";
  } catch (const fdm::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("exactly two of an airspeed"), std::string::npos) << e.what();
  }
  try {
    fdm::parse_scenario(trimmed_scenario("<calibrated_airspeed unit=\"kt\">30</calibrated_airspeed><climb_rate>0</climb_rate>"),
                        "slow.xml");
    FAIL() << "trimmed below the stall";
  } catch (const fdm::FileError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("slow.xml"), std::string::npos) << what;
    EXPECT_NE(what.find("trimmed_start"), std::string::npos) << what;
    EXPECT_NE(what.find("no steady flight"), std::string::npos) << what;
  }
}

}  // namespace
