// The flight controls between the cockpit and the surfaces (fdm/flight_controls.h): gearing tables,
// rate-limited actuators as discrete states, their effect on trim and flight, and the reader's errors.
#include <cmath>
#include <limits>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "fdm/file_error.h"
#include "fdm/flight_controls.h"
#include "fdm/simulation.h"
#include "fdm/trim.h"
#include "fdm/units.h"
#include "fdm/vehicle_reader.h"
#include "support/refdata.h"

namespace {

using fdm::ControlAxis;
using fdm::Controls;
using fdm::FlightControls;
using fdm::SurfaceChannel;
using fdm::Table1D;

std::string c172_text() {
  std::ifstream in(flightsim::test::data_dir() / "aircraft" / "c172" / "aircraft.xml");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string edit(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// The C172's pitch gearing, as written in its file (the first table after <channel input="pitch">).
const std::string kLinearPitch = "<channel input=\"pitch\">\n      <gearing>\n        <table x=\"input\">\n          -1 -1\n           1  1";

std::string vehicle_error(const std::string& xml) {
  try {
    fdm::parse_vehicle(xml, "bad.xml");
  } catch (const fdm::FileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

TEST(FlightControls, WithoutChannelsEverySurfaceIsAtItsInput) {
  const FlightControls none;
  Controls pilot;
  pilot.pitch = 0.3;
  pilot.flaps = 0.7;
  EXPECT_EQ(none.state_count(), 0u);
  const Controls c = none.positions(pilot, {});
  EXPECT_EQ(c.pitch, 0.3);
  EXPECT_EQ(c.flaps, 0.7);
}

TEST(FlightControls, GearingMapsTheInputThroughItsTable) {
  // A stick-shaping curve: half the travel at half the stick would be linear; this gives 0.25.
  SurfaceChannel pitch{ControlAxis::Pitch, Table1D({-1.0, -0.5, 0.0, 0.5, 1.0}, {-1.0, -0.25, 0.0, 0.25, 1.0}), {}};
  const FlightControls fcs({pitch});
  Controls pilot;
  pilot.pitch = 0.75;  // halfway between 0.5 and 1: 0.625
  pilot.roll = 0.4;    // no channel: unchanged
  EXPECT_DOUBLE_EQ(fcs.commanded(pilot).pitch, 0.625);
  EXPECT_DOUBLE_EQ(fcs.positions(pilot, {}).pitch, 0.625);
  EXPECT_EQ(fcs.positions(pilot, {}).roll, 0.4);
  EXPECT_EQ(fcs.state_count(), 0u);  // no actuator: no state
}

TEST(FlightControls, AFiniteInputIsHeldAtTheStopsANonFiniteOneGoesThrough) {
  const FlightControls fcs({SurfaceChannel{ControlAxis::Pitch, Table1D({-1.0, 1.0}, {-1.0, 1.0}), {}}});
  Controls pilot;
  pilot.pitch = 1e9;
  EXPECT_EQ(fcs.commanded(pilot).pitch, 1.0);
  pilot.pitch = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(fcs.commanded(pilot).pitch));  // not full travel: the fault check sees it
}

TEST(FlightControls, AnActuatorRunsAtItsRateWithoutOvershoot) {
  const FlightControls fcs({SurfaceChannel{ControlAxis::Flaps, {}, 10.0}});  // 0..1 in 10 s
  ASSERT_EQ(fcs.state_count(), 2u);
  std::vector<double> x(2, 0.0);
  Controls pilot;
  pilot.flaps = 0.0;
  const double dt = 0.01;
  fcs.advance(pilot, x, dt);  // the first drive puts the flaps at their lever
  EXPECT_EQ(fcs.positions(pilot, x).flaps, 0.0);
  pilot.flaps = 1.0;
  EXPECT_EQ(fcs.positions(pilot, x).flaps, 0.0);  // the lever moved, the flaps not yet
  for (int i = 1; i <= 300; ++i) {
    fcs.advance(pilot, x, dt);
    // Constant speed: 1/10 of the travel per second. Sums of 0.001 carry rounding of ~1e-16 each.
    ASSERT_NEAR(fcs.positions(pilot, x).flaps, 0.001 * i, 1e-13) << "step " << i;
  }
  pilot.flaps = 0.2;  // retract to 0.2: from 0.3 it takes 100 steps, then holds
  for (int i = 0; i < 99; ++i) fcs.advance(pilot, x, dt);
  EXPECT_GT(fcs.positions(pilot, x).flaps, 0.2);
  for (int i = 0; i < 2; ++i) fcs.advance(pilot, x, dt);
  EXPECT_NEAR(fcs.positions(pilot, x).flaps, 0.2, 1e-13);
  for (int i = 0; i < 5; ++i) {
    fcs.advance(pilot, x, dt);
    EXPECT_EQ(fcs.positions(pilot, x).flaps, 0.2);  // reached: exactly, no hunting about it
  }
}

TEST(FlightControls, UntilTheFirstStepTheSurfacesAreAtTheirCommands) {
  // A trim, and the instant before a flight's first step, see the actuated surfaces commanded.
  const FlightControls fcs({SurfaceChannel{ControlAxis::Flaps, Table1D({0.0, 1.0}, {0.0, 0.5}), 9.0}});
  Controls pilot;
  pilot.flaps = 1.0;
  const std::vector<double> fresh(fcs.state_count(), 0.0);
  EXPECT_EQ(fcs.positions(pilot, fresh).flaps, 0.5);
}

std::shared_ptr<const fdm::Vehicle> c172() {
  return fdm::load_vehicle(flightsim::test::data_dir() / "aircraft" / "c172" / "aircraft.xml");
}

fdm::Environment in_the_air() {
  fdm::Environment env;
  env.terrain = nullptr;
  return env;
}

fdm::TrimTarget level_at_1000m(double tas_mps, double flaps) {
  fdm::TrimTarget t;
  t.position.height_m = 1000.0;
  t.tas_mps = tas_mps;
  t.climb_mps = 0.0;
  t.controls.flaps = flaps;
  return t;
}

TEST(FlightControls, TheC172sFlapsTakeTheirTravelTimeInFlight) {
  const auto v = c172();
  const fdm::Environment env = in_the_air();
  const fdm::TrimResult trimmed = fdm::trim(*v, env, level_at_1000m(45.0, 0.0));
  ASSERT_TRUE(trimmed.converged) << trimmed.failure;
  fdm::Simulation sim(v, env, trimmed.initial, 0.002);
  Controls c = trimmed.controls;
  sim.step(c);
  EXPECT_EQ(sim.surfaces().flaps, 0.0);
  c.flaps = 1.0;  // the lever to 30 deg: the file's motor takes 9 s for it
  for (int i = 0; i < 2250; ++i) sim.step(c);  // 4.5 s
  EXPECT_NEAR(sim.surfaces().flaps, 0.5, 1e-12);
  EXPECT_NEAR(v->surface_deflections(sim.surfaces()).flap_rad, 15.0 * fdm::units::deg_rad, 1e-10);
  EXPECT_EQ(sim.conditions().controls.flaps, sim.surfaces().flaps);  // what the components read
  EXPECT_EQ(sim.controls().flaps, 1.0);                              // what the pilot set
  for (int i = 0; i < 2500; ++i) sim.step(c);
  EXPECT_EQ(sim.surfaces().flaps, 1.0);
}

TEST(FlightControls, ARestoredFlightGoesOnBitForBitWithItsFlapsHalfway) {
  const auto v = c172();
  const fdm::Environment env = in_the_air();
  fdm::InitialConditions ic;
  ic.position.height_m = 1000.0;
  ic.airspeed_mps = 45.0;
  ic.in_flight = true;
  fdm::Simulation a(v, env, ic, 0.002), b(v, env, ic, 0.002);
  Controls c;
  c.throttle = 0.6;
  a.step(c);  // flaps up, then the lever to full: the motor runs
  c.flaps = 1.0;
  for (int i = 0; i < 1000; ++i) a.step(c);  // 2 s: flaps 2/9 of the way
  ASSERT_GT(a.surfaces().flaps, 0.2);
  ASSERT_LT(a.surfaces().flaps, 0.25);
  for (int i = 0; i < 300; ++i) b.step({});  // elsewhere, flaps up
  b.restore(a.state(), a.step_count(), a.discrete_states(), a.fuel_kg(), a.controls());
  EXPECT_EQ(b.surfaces().flaps, a.surfaces().flaps);
  for (int i = 0; i < 500; ++i) {
    a.step(c);
    b.step(c);
  }
  EXPECT_EQ(a.state().vel_body_mps, b.state().vel_body_mps);
  EXPECT_EQ(a.state().pos_ecef_m, b.state().pos_ecef_m);
  EXPECT_EQ(a.surfaces().flaps, b.surfaces().flaps);
}

TEST(FlightControls, TrimSolvesThroughTheGearingAndReportsTheDeflections) {
  // Halve the C172's pitch gearing: the trim must find twice the yoke input for the same elevator.
  const std::string text = c172_text();
  const auto linear = fdm::parse_vehicle(text, "c172.xml");
  const auto halved = fdm::parse_vehicle(
      edit(text, kLinearPitch,
           "<channel input=\"pitch\">\n      <gearing>\n        <table x=\"input\">\n          -1 -0.5\n           1  0.5"),
      "c172_halved.xml");
  const fdm::Environment env = in_the_air();
  const fdm::TrimTarget t = level_at_1000m(30.0, 1.0);  // slow, full flaps: a clearly non-zero elevator
  const fdm::TrimResult a = fdm::trim(*linear, env, t), b = fdm::trim(*halved, env, t);
  ASSERT_TRUE(a.converged && b.converged) << a.failure << b.failure;
  ASSERT_GT(std::abs(a.controls.pitch), 0.05);
  // The solver stops at residuals ~1e-9 m/s^2; the inputs it finds agree to ~1e-7 of their size.
  EXPECT_NEAR(b.controls.pitch, 2.0 * a.controls.pitch, 1e-6);
  EXPECT_NEAR(b.deflections.elevator_rad, a.deflections.elevator_rad, 1e-6);
  // The deflection is the stabilizer's: stick back is trailing edge up, 28 deg at full travel.
  const double travel = (a.controls.pitch > 0.0 ? 28.0 : 23.0) * fdm::units::deg_rad;
  EXPECT_NEAR(a.deflections.elevator_rad, -a.controls.pitch * travel, 1e-12);
}

TEST(FlightControlsReader, NamesTheFileLineAndWhatIsWrong) {
  const std::string text = c172_text();
  const std::string flaps = "<channel input=\"flaps\">";
  EXPECT_NE(vehicle_error(edit(text, flaps, "<channel input=\"elevator\">")).find("input=\"pitch\", \"roll\""),
            std::string::npos);
  EXPECT_NE(vehicle_error(edit(text, flaps, "<channel input=\"pitch\">")).find("a second one for \"pitch\""),
            std::string::npos);
  EXPECT_NE(vehicle_error(edit(text, "<full_travel_time unit=\"s\">9<", "<full_travel_time unit=\"s\">0<"))
                .find("full_travel_time"),
            std::string::npos);
  const std::string beyond = vehicle_error(edit(text, "-1 -1\n           1  1", "-1 -1\n           1  1.5"));
  EXPECT_NE(beyond.find("bad.xml"), std::string::npos);
  EXPECT_NE(beyond.find("positions within the surface's travel, -1 to 1"), std::string::npos) << beyond;
  EXPECT_NE(beyond.find("1.5 at input 1"), std::string::npos) << beyond;
}

}  // namespace
