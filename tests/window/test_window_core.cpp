// The window's logic without Qt: command lines, flight setups, the controls' hand-over, texts.
#include <cmath>
#include <filesystem>
#include <limits>

#include <gtest/gtest.h>

#include "fdm/ground_start.h"
#include "fdm/heightfield_terrain.h"
#include "fdm/scenario.h"
#include "flightsim/window/control_handover.h"
#include "fdm/vehicle_reader.h"
#include "flightsim/window/flight_setup.h"
#include "flightsim/window/loading_check.h"
#include "flightsim/window/status_text.h"
#include "flightsim/window/window_options.h"

namespace flightsim::window {
namespace {

const std::filesystem::path kData = FLIGHTSIM_DATA_DIR;

TEST(WindowRequest, EmptyCommandLineOpensTheWindowOnlyWithADisplay) {
  EXPECT_TRUE(window_request({}, true).has_value());
  EXPECT_FALSE(window_request({}, false).has_value());
  EXPECT_FALSE(window_request({"run", "x.xml"}, true).has_value());  // the CLI's
}

TEST(WindowRequest, ReplayAndWindowOptions) {
  const auto r = window_request({"replay", "a.flrec", "--view", "tower"}, false);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->replay, std::filesystem::path("a.flrec"));
  EXPECT_EQ(r->view, "tower");
  const auto w = window_request({"window", "--aircraft", "r44", "--benchmark", "20", "--size", "1024x600"}, false);
  ASSERT_TRUE(w);
  EXPECT_EQ(w->aircraft, "r44");
  EXPECT_DOUBLE_EQ(w->benchmark_s, 20.0);
  EXPECT_EQ(w->width, 1024);
  EXPECT_EQ(w->height, 600);
  EXPECT_TRUE(w->explicit_size);
}

TEST(WindowRequest, BadArgumentsSayWhatWasExpected) {
  EXPECT_THROW(window_request({"replay"}, true), WindowUsageError);
  EXPECT_THROW(window_request({"window", "--benchmark", "-1"}, true), WindowUsageError);
  EXPECT_THROW(window_request({"window", "--size", "10x10"}, true), WindowUsageError);
  EXPECT_THROW(window_request({"window", "--colour"}, true), WindowUsageError);
  try {
    window_request({"window", "--benchmark", "soon"}, true);
    FAIL();
  } catch (const WindowUsageError& e) {
    EXPECT_NE(std::string(e.what()).find("'soon'"), std::string::npos) << e.what();
  }
}

class FlightSetupTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { airfield_ = new fdm::HeightfieldTerrain(fdm::default_heightfield()); }
  static void TearDownTestSuite() { delete airfield_; }
  fdm::Scenario read(const FlightSetup& s) {
    return fdm::parse_scenario(scenario_xml(s, vehicle_file(kData, s.aircraft), *airfield_), "setup.xml");
  }
  static fdm::HeightfieldTerrain* airfield_;
};
fdm::HeightfieldTerrain* FlightSetupTest::airfield_ = nullptr;

TEST_F(FlightSetupTest, RunwayStartIsTheGroundStartOfTheFdmsReader) {
  FlightSetup s;
  s.runway = "27";
  const fdm::Scenario sc = read(s);
  const auto rwy = fdm::runway_position(*airfield_, "27", 10.0);
  ASSERT_TRUE(rwy);
  // The reader's ground start at the same runway end: the same place to well under a metre (the
  // settling lowers the aircraft onto its gear, it does not move it along the ground).
  const fdm::Ellipsoid& e = fdm::Ellipsoid::wgs84();
  const Eigen::Vector3d a = e.to_ecef(sc.initial.position), b = e.to_ecef(rwy->position);
  EXPECT_LT((a - b).head<2>().norm(), 1.0);
  // The 3 s settle on the gear may turn it by thousandths of a degree, nothing like a runway's width.
  EXPECT_NEAR(sc.initial.attitude.heading_rad, rwy->heading_rad, 1e-3);
  EXPECT_TRUE(sc.controls.parking_brake);
  EXPECT_DOUBLE_EQ(sc.step_s, 0.002);
}

TEST_F(FlightSetupTest, AirStartIsTrimmedOnTheCentreLineAtTheGivenHeightAndSpeed) {
  const FlightSetup s = final_approach("c172", "09");
  const fdm::Scenario sc = read(s);
  const double field = airfield_->parameters().airfield.reference.height_m;
  EXPECT_NEAR(sc.initial.position.height_m, field + 304.8, 1e-6);  // 1000 ft above the field
  const auto on_final = fdm::runway_position(*airfield_, "09", -5000.0);
  EXPECT_NEAR(sc.initial.position.latitude_rad, on_final->position.latitude_rad, 1e-9);
  EXPECT_NEAR(sc.initial.position.longitude_rad, on_final->position.longitude_rad, 1e-9);
  EXPECT_TRUE(sc.initial.in_flight);
  EXPECT_GT(sc.controls.throttle, 0.05);  // the trim's power, which the hand-over holds
}

TEST_F(FlightSetupTest, LoadingAndStepGoIntoTheFile) {
  FlightSetup s;
  s.total_mass_kg = 950.0;
  const fdm::Scenario sc = read(s);
  ASSERT_TRUE(sc.total_mass_kg);
  EXPECT_DOUBLE_EQ(*sc.total_mass_kg, 950.0);
}

TEST_F(FlightSetupTest, SeatsBaggageAndFuelGoIntoTheFileAndLoadTheVehicle) {
  FlightSetup s;
  s.loading.station_mass_kg = {{"pilot", 85.0}, {"copilot", 70.0}, {"baggage", 20.0}};
  s.loading.fuel_mass_kg = {{"left", 60.0}, {"right", 55.0}};
  const fdm::Scenario sc = read(s);
  EXPECT_EQ(sc.loading.station_mass_kg, s.loading.station_mass_kg);
  EXPECT_EQ(sc.loading.fuel_mass_kg, s.loading.fuel_mass_kg);
  // The vehicle the FDM flies carries it: the C172's default loading plus what changed.
  const auto base = fdm::load_vehicle(vehicle_file(kData, "c172"));
  const auto loaded = fdm::load_scenario_vehicle(sc);
  const double pilot0 = base->stations().front().mass_kg;  // 180 lb
  const double fuel0 = base->fuel_tanks()[0].initial_kg + base->fuel_tanks()[1].initial_kg;
  EXPECT_NEAR(loaded->mass().mass_kg - base->mass().mass_kg, (85.0 - pilot0) + 70.0 + 20.0 + (115.0 - fuel0), 1e-9);
}

TEST(LoadingCheck, GivesMassAndCentreOrTheLibrarysMessage) {
  const auto c172 = fdm::load_vehicle(vehicle_file(kData, "c172"));
  const LoadingCheck ok = check_loading(*c172, default_loading(*c172));
  ASSERT_TRUE(ok.ok()) << ok.error;
  EXPECT_NEAR(ok.mass_kg, c172->mass().mass_kg, 1e-9);  // the default loading is the file's
  EXPECT_NEAR(ok.cg_x_m, c172->mass().cm_body_m().x(), 1e-12);
  ASSERT_TRUE(ok.cg_limits_x_m);  // the C172 file has the handbook's envelope
  EXPECT_LE(ok.cg_x_m, ok.cg_limits_x_m->first);
  EXPECT_GE(ok.cg_x_m, ok.cg_limits_x_m->second);

  fdm::Loading heavy_baggage = default_loading(*c172);
  for (auto& [name, kg] : heavy_baggage.station_mass_kg)
    if (name == "baggage") kg = 100.0;  // the placard says 120 lb (54 kg)
  const LoadingCheck bad = check_loading(*c172, heavy_baggage);
  EXPECT_FALSE(bad.ok());
  std::string expected;
  try {
    (void)c172->with_loading(heavy_baggage);
  } catch (const std::exception& e) {
    expected = e.what();
  }
  EXPECT_FALSE(expected.empty());
  EXPECT_EQ(bad.error, expected);  // the library's own words
}

TEST_F(FlightSetupTest, WrittenFilesAreNamedByTheirContents) {
  const auto dir = std::filesystem::temp_directory_path() / "flightsim_window_core_test";
  FlightSetup a, b;
  b.runway = "09";
  const auto fa = write_scenario(a, kData, *airfield_, dir), fa2 = write_scenario(a, kData, *airfield_, dir);
  const auto fb = write_scenario(b, kData, *airfield_, dir);
  EXPECT_EQ(fa, fa2);
  EXPECT_NE(fa, fb);
  EXPECT_EQ(fdm::load_scenario(fb).name, "c172 on runway 09");
  std::filesystem::remove_all(dir);
}

TEST(FlyableAircraft, AreTheFoldersWithAPanel) {
  const auto names = flyable_aircraft(kData);
  EXPECT_NE(std::find(names.begin(), names.end(), "c172"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "nasa_brick"), names.end());  // no panel
}

fdm::Controls trimmed() {
  fdm::Controls c;
  c.throttle = 0.6;
  c.pitch = -0.1;
  c.pitch_trim = 0.2;
  c.parking_brake = true;
  return c;
}

TEST(ControlHandover, TheStartHoldsUntilThePilotMovesAControl) {
  ControlHandover h;
  h.start(trimmed());
  fdm::Controls pilot;  // keyboard at rest: throttle 0, stick centred
  fdm::Controls out = h.mix(pilot);
  EXPECT_DOUBLE_EQ(out.throttle, 0.6);
  EXPECT_DOUBLE_EQ(out.pitch, -0.1);
  EXPECT_DOUBLE_EQ(out.pitch_trim, 0.2);
  pilot.throttle = ControlHandover::kPickup / 2;  // noise, not a move
  EXPECT_DOUBLE_EQ(h.mix(pilot).throttle, 0.6);
  pilot.throttle = 0.3;  // a move: the throttle is the pilot's from now on, even back at 0
  EXPECT_DOUBLE_EQ(h.mix(pilot).throttle, 0.3);
  pilot.throttle = 0.0;
  out = h.mix(pilot);
  EXPECT_DOUBLE_EQ(out.throttle, 0.0);
  EXPECT_DOUBLE_EQ(out.pitch, -0.1);  // untouched controls still hold
  pilot.roll = 0.5;
  EXPECT_DOUBLE_EQ(h.mix(pilot).roll, 0.5);
  EXPECT_DOUBLE_EQ(h.mix(pilot).brake_left, 0.0);  // brakes are always the pilot's
}

TEST(ControlHandover, AToggleActsOnTheSettingInEffect) {
  ControlHandover h;
  h.start(trimmed());
  fdm::Controls pilot;
  EXPECT_TRUE(h.mix(pilot).parking_brake);  // the ground start's brake is set
  pilot.parking_brake = true;                // the pilot's first press releases it
  EXPECT_FALSE(h.mix(pilot).parking_brake);
  pilot.parking_brake = false;               // and the next sets it again
  EXPECT_TRUE(h.mix(pilot).parking_brake);
}

TEST(ControlHandover, ARestartTakesThePilotsControlsOfThatMomentAsTheReference) {
  ControlHandover h;
  h.start(trimmed());
  fdm::Controls pilot;
  pilot.throttle = 0.9;
  h.mix(pilot);
  h.start(trimmed());  // a reset with the throttle left at 0.9
  EXPECT_DOUBLE_EQ(h.mix(pilot).throttle, 0.6);
}

TEST(StatusText, TimesAndTelemetry) {
  EXPECT_EQ(sim_time_text(65.25), "1:05.2");
  EXPECT_EQ(sim_time_text(3725.0), "1:02:05.0");
  fdm::rt::Snapshot s;
  s.run_state = fdm::rt::RunState::Running;
  s.telemetry.lateness_p99_ns = 1'250'000;
  s.telemetry.dropped_steps = 3;
  s.time_acceleration = 2.0;
  EXPECT_EQ(fdm_status_text(s, 500.0), "FDM 500 Hz · late p99 1.25 ms · dropped 3 · x2");
  s.run_state = fdm::rt::RunState::Paused;
  EXPECT_NE(fdm_status_text(s, 0.0).find("PAUSED"), std::string::npos);
}

TEST(StatusText, FaultAndCrashSayWhatAndWhen) {
  fdm::rt::Fault f;
  f.active = true;
  f.time_s = 12.5;
  f.step = 6250;
  f.value = std::numeric_limits<double>::quiet_NaN();
  std::snprintf(f.variable.data(), f.variable.size(), "vel_body_mps.z");
  const std::string t = fault_text(f);
  EXPECT_NE(t.find("t = 12.500 s"), std::string::npos) << t;
  EXPECT_NE(t.find("step 6250"), std::string::npos) << t;
  EXPECT_NE(t.find("vel_body_mps.z became nan"), std::string::npos) << t;
  fdm::rt::Event e{fdm::rt::EventKind::GroundImpact, 30.0, 7.5, 0.0};
  EXPECT_TRUE(is_crash(e));
  EXPECT_NE(event_text(e).find("7.5 m/s"), std::string::npos);
  fdm::rt::Event over{fdm::rt::EventKind::Overspeed, 1.0, 163.0 * 0.514444, 158.0 * 0.514444};
  EXPECT_FALSE(is_crash(over));
  EXPECT_NE(event_text(over).find("163 KIAS (never exceed 158 KIAS)"), std::string::npos) << event_text(over);
  // The gear's crash kinds say what happened in the units a pilot reads.
  const fdm::rt::Event strut{fdm::rt::EventKind::StrutOverTravel, 2.0, 0.0812, 0.0762};
  EXPECT_TRUE(is_crash(strut));
  EXPECT_NE(event_text(strut).find("strut bottomed out (compressed 81 mm; its stroke is 76 mm)"), std::string::npos)
      << event_text(strut);
  const fdm::rt::Event hard{fdm::rt::EventKind::HardLanding, 3.0, 3.048, 2.0};
  EXPECT_NE(event_text(hard).find("sinking at 3.0 m/s (600 ft/min; the gear takes 2.0 m/s)"), std::string::npos)
      << event_text(hard);
  EXPECT_NE(event_text({fdm::rt::EventKind::StructureStrike, 4.0, 1.5, 0.0}).find("airframe struck the ground"),
            std::string::npos);
}

}  // namespace
}  // namespace flightsim::window
