// Mass and balance (fdm/loading.h): stations and tanks loaded by name within the limits the
// aircraft file declares (the C172P's from its information manual), and a scenario's <loading>.
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "fdm/file_error.h"
#include "fdm/loading.h"
#include "fdm/scenario.h"
#include "fdm/vehicle_reader.h"
#include "support/refdata.h"

namespace {

constexpr double kLb = 0.45359237;  // kg
constexpr double kIn = 0.0254;      // m

const fdm::Vehicle& c172() {
  static const auto v = fdm::load_vehicle(flightsim::test::data_dir() / "aircraft/c172/aircraft.xml");
  return *v;
}

std::string error_of(const fdm::Loading& l) {
  try {
    (void)c172().with_loading(l);
  } catch (const fdm::LoadingError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Loading, TheC172DeclaresItsStationsAndHandbookLimits) {
  const auto& st = c172().stations();
  ASSERT_EQ(st.size(), 5u);
  EXPECT_EQ(st[0].name, "pilot");
  EXPECT_NEAR(st[0].mass_kg, 180 * kLb, 1e-12);
  EXPECT_EQ(st[4].name, "baggage");
  EXPECT_NEAR(*st[4].max_mass_kg, 120 * kLb, 1e-12);
  EXPECT_NEAR(*c172().load_limits().max_total_mass_kg, 2400 * kLb, 1e-12);
  // The default loading (1500 + 180 + 200 lb): 1880 lb.
  EXPECT_NEAR(c172().mass().mass_kg, 1880 * kLb, 1e-9);
}

// Adding point masses moves the centre of mass to the mass-weighted mean of the parts (2.213):
// computed here by hand from the stations' arms, to rounding.
TEST(Loading, StationsAndFuelMoveTheCentreOfMassAsTheirMoments) {
  const fdm::Vehicle& v = c172();
  fdm::Loading l;
  l.station_mass_kg = {{"copilot", 170 * kLb}, {"baggage", 50 * kLb}};
  l.fuel_mass_kg = {{"left", 150 * kLb}, {"right", 150 * kLb}};
  const fdm::Vehicle loaded = v.with_loading(l);
  const double m0 = v.mass().mass_kg, x0 = v.mass().cm_body_m().x();
  const double dm = (170 + 50 + 100) * kLb;  // the fuel goes from 2 x 100 to 2 x 150 lb
  const double dmx = (170 * 5 + 50 * -54 + 100 * -15) * kLb * kIn;
  EXPECT_NEAR(loaded.mass().mass_kg, m0 + dm, 1e-9);
  EXPECT_NEAR(loaded.mass().cm_body_m().x(), (m0 * x0 + dmx) / (m0 + dm), 1e-12);
  EXPECT_NEAR(loaded.fuel_tanks()[0].initial_kg, 150 * kLb, 1e-12);
  EXPECT_NEAR(loaded.stations()[1].mass_kg, 170 * kLb, 1e-12);
  // What the loading does not name keeps the default.
  EXPECT_NEAR(loaded.stations()[0].mass_kg, 180 * kLb, 1e-12);
}

TEST(Loading, ALimitBrokenIsNamedWithWhatWasExpectedAndFound) {
  fdm::Loading bags;
  bags.station_mass_kg = {{"baggage", 150 * kLb}};
  EXPECT_NE(error_of(bags).find("station 'baggage': expected a mass from 0 to 54.43"), std::string::npos)
      << error_of(bags);

  fdm::Loading unknown;
  unknown.station_mass_kg = {{"jump_seat", 80.0}};
  EXPECT_NE(error_of(unknown).find("'pilot', 'copilot'"), std::string::npos) << error_of(unknown);
  EXPECT_NE(error_of(unknown).find("found 'jump_seat'"), std::string::npos);

  fdm::Loading tank;
  tank.fuel_mass_kg = {{"right", 200 * kLb}};  // capacity 185 lb
  EXPECT_NE(error_of(tank).find("fuel tank 'right'"), std::string::npos) << error_of(tank);

  fdm::Loading negative;
  negative.station_mass_kg = {{"pilot", -1.0}};
  EXPECT_NE(error_of(negative).find("found -1 kg"), std::string::npos) << error_of(negative);
}

// Four 200 lb people, full tanks and full baggage: 2790 lb, over the 2400 lb maximum.
TEST(Loading, OverTheMaximumTakeOffMassIsRefused) {
  fdm::Loading full;
  full.station_mass_kg = {{"pilot", 200 * kLb}, {"copilot", 200 * kLb}, {"left_passenger", 200 * kLb},
                          {"right_passenger", 200 * kLb}, {"baggage", 120 * kLb}};
  full.fuel_mass_kg = {{"left", 185 * kLb}, {"right", 185 * kLb}};
  EXPECT_NE(error_of(full).find("the total mass: expected at most 1088.6"), std::string::npos) << error_of(full);
}

// The handbook's classic aft-loading case: a light pilot, two heavy rear passengers, full baggage
// and the default 200 lb of fuel. 2340 lb with its centre at -8.75 in (49.75 in aft of the datum),
// behind the 47.3 in limit; 180 lb passengers and no baggage sit at -5.89 in (46.9 in), inside.
TEST(Loading, AnAftCentreOfMassIsRefusedAndTheEnvelopeInterpolates) {
  fdm::Loading aft;
  aft.station_mass_kg = {{"pilot", 120 * kLb}, {"left_passenger", 200 * kLb}, {"right_passenger", 200 * kLb},
                         {"baggage", 120 * kLb}};
  EXPECT_NE(error_of(aft).find("the centre of mass at"), std::string::npos) << error_of(aft);
  EXPECT_NE(error_of(aft).find("aft limit"), std::string::npos);
  aft.station_mass_kg = {{"pilot", 120 * kLb}, {"left_passenger", 180 * kLb}, {"right_passenger", 180 * kLb}};
  EXPECT_EQ(error_of(aft), "no error");

  // Forward limit: 6.0 in to 1950 lb, straight to 2.5 in at 2400 lb; held beyond both ends.
  const auto& env = c172().load_limits().cg_envelope;
  EXPECT_NEAR(fdm::cg_limits_at(env, 2175 * kLb).first, 4.25 * kIn, 1e-12);
  EXPECT_NEAR(fdm::cg_limits_at(env, 1600 * kLb).first, 6.0 * kIn, 1e-12);
  EXPECT_NEAR(fdm::cg_limits_at(env, 2600 * kLb).first, 2.5 * kIn, 1e-12);
  EXPECT_NEAR(fdm::cg_limits_at(env, 2175 * kLb).second, -6.3 * kIn, 1e-12);
}

std::string scenario_with(const std::string& loading) {
  return R"(<scenario name="t"><vehicle file="../../aircraft/c172/aircraft.xml"/><earth model="wgs84_rotating"/>
<initial_state><latitude unit="deg">47</latitude><longitude unit="deg">8</longitude><altitude unit="m">1000</altitude>
<velocity_ned unit="m/s">50 0 0</velocity_ned><attitude unit="deg"><roll>0</roll><pitch>0</pitch><heading>0</heading></attitude><body_rates unit="deg/s">0 0 0</body_rates></initial_state>
<run><duration unit="s">1</duration><step unit="s">0.01</step><output_interval unit="s">1</output_interval></run>
)" + loading + "\n</scenario>";
}

TEST(Loading, AScenarioLoadsStationsAndFuelByName) {
  const auto name = flightsim::test::data_dir() / "scenarios/c172/loading-test.xml";
  const fdm::Scenario s = fdm::parse_scenario(
      scenario_with(R"(<loading><station name="copilot" unit="lb">170</station><fuel tank="left" unit="lb">60</fuel></loading>)"),
      name);
  const auto v = fdm::load_scenario_vehicle(s);
  EXPECT_NEAR(v->mass().mass_kg, (1880 + 170 - 40) * kLb, 1e-9);
  EXPECT_NEAR(v->fuel_tanks()[0].initial_kg, 60 * kLb, 1e-12);
}

TEST(Loading, AScenarioBeyondALimitNamesTheFileTheElementAndTheLimit) {
  const auto name = flightsim::test::data_dir() / "scenarios/c172/loading-test.xml";
  try {
    (void)fdm::parse_scenario(scenario_with(R"(<loading><station name="baggage" unit="lb">150</station></loading>)"), name);
    FAIL() << "no error";
  } catch (const fdm::FileError& e) {
    EXPECT_EQ(e.element(), "loading");
    EXPECT_EQ(e.line(), 5);
    EXPECT_NE(std::string(e.what()).find("station 'baggage'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("loading-test.xml"), std::string::npos) << e.what();
  }
}

}  // namespace
