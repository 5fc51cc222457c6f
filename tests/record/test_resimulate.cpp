// Re-simulation: a flight recorded on the FDM thread, with inputs, pause, reset, reposition,
// freezes and a fault in it, runs again from the recording to the same states, bit for bit;
// and a recording that does not match is caught at the first frame that differs.
#include <gtest/gtest.h>

#include <cstring>

#include "fdm/record/resimulate.h"
#include "fdm/record/session.h"
#include "fixtures.h"
#include "flight.h"

namespace {

using fdm::rt::Command;
using fdm::rt::Runtime;
using flightsim::test::stick;

fdm::InitialConditions elsewhere() {
  fdm::InitialConditions ic = flightsim::test::start_ic();
  ic.position.height_m = 1500.0;
  ic.airspeed_mps = 40.0;  // trimmed-style start: velocity from airspeed and attitude
  ic.airspeed_angles.alpha_rad = 0.05;
  return ic;
}

// Every kind of command that changes the state, and inputs that change, at known steps.
flightsim::test::Script busy_flight() {
  flightsim::test::Script s;
  s.emplace(0, [](Runtime& rt) { rt.set_inputs(stick(0.1, 0.0, 0.5)); });
  s.emplace(50, [](Runtime& rt) { rt.set_inputs(stick(-0.2, 0.3, 0.8)); });
  s.emplace(80, [](Runtime& rt) { rt.send(Command::pause()); });
  s.emplace(80, [](Runtime& rt) { rt.set_inputs(stick(0.4, -0.1, 0.2)); });  // changed while paused
  s.emplace(80, [](Runtime& rt) { rt.send(Command::resume()); });
  s.emplace(120, [](Runtime& rt) { rt.send(Command::reset()); });
  s.emplace(150, [](Runtime& rt) { rt.send(Command::reposition(elsewhere())); });
  s.emplace(170, [](Runtime& rt) {
    fdm::rt::Freezes f;
    f.attitude = true;
    rt.send(Command::set_freezes(f));
  });
  s.emplace(190, [](Runtime& rt) { rt.send(Command::set_freezes({})); });
  s.emplace(200, [](Runtime& rt) { rt.send(Command::time_acceleration(4.0)); });
  s.emplace(210, [](Runtime& rt) { rt.set_inputs(stick(0.0, 0.0, 0.99)); });  // NaN force: a fault
  s.emplace(210, [](Runtime& rt) { rt.set_inputs(stick(0.0, 0.5, 0.3)); });
  s.emplace(210, [](Runtime& rt) { rt.send(Command::reset()); });             // out of the fault
  return s;
}

fdm::record::Recording busy_recording() {
  const auto records = flightsim::test::fly(flightsim::test::spool_vehicle(), busy_flight(), 300);
  return flightsim::test::recording_of(flightsim::test::header_of_test_flight(), records);
}

fdm::Simulation fresh_simulation(const fdm::record::Recording& rec) {
  return fdm::record::simulation_of(rec.header, flightsim::test::spool_vehicle());
}

TEST(Resimulation, ReproducesARecordedFlightBitForBitThroughPauseResetRepositionFreezesAndAFault) {
  const auto rec = busy_recording();
  // The flight is what the script says, or the test would test less than it claims.
  ASSERT_TRUE(rec.warnings.empty()) << rec.warnings.front();
  ASSERT_EQ(rec.frames.size(), 301u);
  ASSERT_TRUE(rec.contiguous());
  ASSERT_EQ(rec.faults.size(), 1u);
  EXPECT_STREQ(rec.faults[0].fault.variable.data(), "vel_body_mps.x");
  std::vector<Command::Kind> kinds;
  for (const auto& c : rec.commands) kinds.push_back(c.kind);
  using K = Command::Kind;
  EXPECT_EQ(kinds, (std::vector<K>{K::Pause, K::Resume, K::Reset, K::Reposition, K::SetFreezes, K::SetFreezes,
                                   K::SetTimeAcceleration, K::Reset, K::Shutdown}));
  EXPECT_EQ(rec.frames[121].step, 1u);  // the reset after serial 120 started the count again
  EXPECT_EQ(rec.frames.back().component_count, 1u);
  EXPECT_NE(rec.frames.back().inputs.roll, 0.0);

  const auto result = fdm::record::resimulate(rec, fresh_simulation(rec));
  EXPECT_TRUE(result.identical()) << result.incomplete
                                  << (result.divergence ? " diverged at " + result.divergence->variable : "");
  EXPECT_EQ(result.frames_checked, rec.frames.size());
}

// The check can fail: one bit of one recorded state, or one recorded input, is enough.
TEST(Resimulation, FindsTheFirstFrameThatDiffersByOneBit) {
  auto rec = busy_recording();
  auto bad_state = rec;
  std::uint64_t bits;
  std::memcpy(&bits, &bad_state.frames[200].vel_body_mps[1], 8);
  bits ^= 1;  // the last bit of the mantissa
  std::memcpy(&bad_state.frames[200].vel_body_mps[1], &bits, 8);
  auto r = fdm::record::resimulate(bad_state, fresh_simulation(bad_state));
  ASSERT_TRUE(r.divergence.has_value());
  EXPECT_EQ(r.divergence->serial, 200u);
  EXPECT_EQ(r.divergence->variable, "vel_body_mps[1]");
  EXPECT_EQ(r.frames_checked, 200u);

  auto bad_input = rec;
  bad_input.frames[60].inputs.pitch += 1e-12;
  r = fdm::record::resimulate(bad_input, fresh_simulation(bad_input));
  ASSERT_TRUE(r.divergence.has_value());
  EXPECT_EQ(r.divergence->serial, 60u);
}

TEST(Resimulation, SaysWhyItCannotGoOn) {
  auto rec = busy_recording();
  auto gap = rec;
  gap.frames.erase(gap.frames.begin() + 100);
  auto r = fdm::record::resimulate(gap, fresh_simulation(gap));
  EXPECT_FALSE(r.identical());
  EXPECT_EQ(r.incomplete, "steps 100 to 100 are missing");

  flightsim::test::Script s;
  s.emplace(30, [](Runtime& rt) { rt.send(Command::change_vehicle(flightsim::test::spool_vehicle("another"))); });
  const auto changed = flightsim::test::recording_of(flightsim::test::header_of_test_flight(),
                                                     flightsim::test::fly(flightsim::test::spool_vehicle(), s, 60));
  r = fdm::record::resimulate(changed, fresh_simulation(changed));
  EXPECT_EQ(r.incomplete, "a change of vehicle (to \"another\") after step 30 cannot be re-run");
  EXPECT_EQ(r.frames_checked, 31u);
}

}  // namespace
