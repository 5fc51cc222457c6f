// Crash events of a landing: a C172 dropped onto flat ground from its resting attitude. The sink
// rate at touchdown decides (the aircraft file's max_touchdown_sink_rate, 10.2 ft/s = 3.11 m/s
// from 14 CFR 23.473(d) and 23.727): dropped from 2 m it touches down at some 6 m/s, a crash; from
// 0.3 m at under 2.5 m/s, a landing. The struts' strokes (the aircraft file's <stroke>, the
// compression of each leg at that limit) decide whether the gear bottoms: from 2 m the main
// struts go beyond theirs; within the limit none does.
#include <gtest/gtest.h>

#include <cmath>

#include "fake_clock.h"
#include "fdm/ground_start.h"
#include "fdm/rt/runtime.h"
#include "fdm/vehicle_reader.h"
#include "support/refdata.h"

namespace {

using fdm::rt::EventKind;

constexpr double kStep = 0.005;  // the C172's scenarios' step
constexpr double kG = 9.80;      // gravity at 45 deg latitude, less the centrifugal part
constexpr double kIn = 0.0254;
constexpr double kNoseStroke = 3.0 * kIn, kMainStroke = 2.0 * kIn;  // the aircraft file's <stroke>s

struct Drop {
  std::vector<fdm::rt::Event> events;
  int wheels_on_ground = 0;
};

// Dropped from `height_m` above its resting place on flat ground (zero elevation), at rest,
// parking brake set, engine off; 2 s on a fake clock.
Drop drop(double height_m) {
  static const auto c172 = fdm::load_vehicle(std::string(FLIGHTSIM_DATA_DIR) + "/aircraft/c172/aircraft.xml");
  const fdm::Environment env;  // WGS-84, ISA, flat ground at zero height
  fdm::GroundStart where;
  where.position = {0.785, 0.1, 0.0};
  where.settle_s = 1.0;
  static const fdm::InitialConditions resting = fdm::ground_start(c172, env, where);
  fdm::InitialConditions ic = resting;
  ic.position.height_m += height_m;
  fdm::rt::RuntimeConfig cfg;
  cfg.realtime_priority = false;
  cfg.end_step = 400;
  cfg.log = [](std::string_view) {};
  flightsim::test::FakeClock clock;
  fdm::rt::Runtime rt(fdm::Simulation(c172, env, ic, kStep), cfg, &clock);
  fdm::Controls brakes;
  brakes.parking_brake = true;
  rt.set_inputs(brakes);
  rt.start();
  rt.join();
  const fdm::rt::Snapshot s = rt.snapshot();
  Drop out;
  for (std::uint64_t n = 0; n < s.event_count && n < fdm::rt::kRecentEvents; ++n) out.events.push_back(s.recent_events[n]);
  out.wheels_on_ground = s.instruments.wheels_on_ground;
  return out;
}

bool crash(const fdm::rt::Event& e) {
  return e.kind == EventKind::HardLanding || e.kind == EventKind::StructureStrike || e.kind == EventKind::GroundImpact ||
         e.kind == EventKind::StrutOverTravel;
}

TEST(CrashEvents, ADropFromTwoMetresIsAHardLanding) {
  const Drop d = drop(2.0);
  const auto hard = std::find_if(d.events.begin(), d.events.end(), [](const auto& e) { return e.kind == EventKind::HardLanding; });
  ASSERT_NE(hard, d.events.end()) << d.events.size() << " events";
  // Free fall from 2 m less the strut's static compression (under 0.3 m) to the wheels' contact:
  // sqrt(2 g 1.7) = 5.77 to sqrt(2 g 2) = 6.26 m/s, taken at most one step (0.05 m/s) early.
  EXPECT_GT(hard->value, 5.7);
  EXPECT_LT(hard->value, 6.27);
  EXPECT_NEAR(hard->limit, 10.2 * 0.3048, 1e-12);  // the vehicle's limit, not the runtime's default
  EXPECT_NEAR(hard->time_s, std::sqrt(2.0 * 2.0 / kG), 0.1);  // the fall takes 0.57 s (less from 1.7 m)
}

TEST(CrashEvents, ADropFromThirtyCentimetresIsALanding) {
  const Drop d = drop(0.3);
  for (const auto& e : d.events) EXPECT_FALSE(crash(e)) << "event kind " << int(e.kind) << " value " << e.value;
  EXPECT_EQ(d.wheels_on_ground, 3);  // it landed, and stands on its three wheels
}

TEST(CrashEvents, ADropFromTwoMetresBottomsTheMainStruts) {
  const Drop d = drop(2.0);
  const auto over = std::find_if(d.events.begin(), d.events.end(), [](const auto& e) { return e.kind == EventKind::StrutOverTravel; });
  ASSERT_NE(over, d.events.end()) << d.events.size() << " events";
  // The stroke of the leg furthest beyond its own when the first one bottoms.
  EXPECT_TRUE(std::abs(over->limit - kMainStroke) < 1e-12 || std::abs(over->limit - kNoseStroke) < 1e-12) << over->limit;
  EXPECT_GT(over->value, over->limit);
  EXPECT_LT(over->value, 20.0 * kIn);  // within the strut's length: it is the first publication beyond the stroke
}

// A firm landing within what the gear is made for: dropped from 0.5 m it touches down at about
// 2.8 m/s, 90 % of the 3.11 m/s limit; no strut goes beyond its stroke, and it is no crash.
TEST(CrashEvents, AFirmTouchdownWithinTheSinkLimitDoesNotBottomTheStruts) {
  const Drop d = drop(0.5);
  for (const auto& e : d.events) EXPECT_FALSE(crash(e)) << "event kind " << int(e.kind) << " value " << e.value;
  EXPECT_EQ(d.wheels_on_ground, 3);
}

}  // namespace
