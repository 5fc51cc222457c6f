// Complete simulation moments: taking control from a recorded frame (the flight goes on exactly
// as recorded) and recordings started in mid-flight (they re-simulate bit for bit).
//
// The flight is the C172's take-off roll (data/scenarios/c172/takeoff.xml) with the stick and
// brakes moving, so every kind of internal state is in use: the engine's shaft speed
// (continuous), the engine running and the tyres' friction anchors (discrete), the fuel burning
// (the mass properties follow it).
#include <algorithm>
#include <atomic>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <optional>
#include <thread>

#include "fake_clock.h"
#include "fdm/record/recorder.h"
#include "fdm/record/resimulate.h"
#include "fdm/record/session.h"
#include "fdm/record/writer.h"
#include "fdm/rt/runtime.h"

namespace {

using flightsim::test::FakeClock;
using fdm::rt::Command;
using fdm::rt::StepRecord;
using fdm::rt::StreamRecord;

const std::filesystem::path kScenario = std::string(FLIGHTSIM_DATA_DIR) + "/scenarios/c172/takeoff.xml";

struct Flight {
  fdm::Scenario scenario = fdm::load_scenario(kScenario);
  std::shared_ptr<const fdm::Vehicle> vehicle = fdm::load_scenario_vehicle(scenario);
  fdm::Simulation start() const { return {vehicle, scenario.environment(), scenario.initial, scenario.step_s}; }
  fdm::record::RecordingHeader header(const fdm::rt::RuntimeConfig& cfg) const {
    return fdm::record::header_for(scenario, kScenario, *vehicle, cfg);
  }
};

// Read once: the default airfield's heightfield takes a while to load.
const Flight& flight() {
  static const Flight f;
  return f;
}

// The inputs of step n: the starter for the first 1.5 s, then full throttle, the stick and the
// brakes moving, so that no two steps are alike.
fdm::Controls inputs_of(const fdm::Controls& base, std::uint64_t n) {
  fdm::Controls c = base;
  c.mixture = 1.0;
  c.starter = n < 300;
  c.parking_brake = false;
  c.throttle = n < 300 ? 0.1 : 1.0;
  c.pitch = 0.3 * std::sin(0.05 * static_cast<double>(n));
  c.yaw = 0.2 * std::cos(0.03 * static_cast<double>(n));
  c.brake_left = n % 200 < 40 ? 0.6 : 0.0;
  return c;
}

fdm::rt::RuntimeConfig config(std::uint64_t end_step) {
  fdm::rt::RuntimeConfig cfg;
  cfg.realtime_priority = false;
  cfg.record_capacity = 4096;
  cfg.end_step = end_step;
  cfg.log = [](std::string_view) {};
  return cfg;
}

// Flies `sim` on a fake clock until `end_step`, with inputs_of(step number) and `at_start` sent
// before the first step; returns the whole record stream. The inputs follow the step number, not
// the record serial: a restore's command and moment records take serials of their own.
std::vector<StreamRecord> fly(fdm::Simulation sim, const fdm::Controls& base, std::uint64_t end_step,
                              std::optional<Command> at_start = std::nullopt) {
  fdm::rt::Runtime* rt = nullptr;
  std::vector<StreamRecord> out;  // FDM thread only (the hook), read after join
  // Until a restore has been applied the next step is the moment's (the steps of the simulation
  // it replaces do not matter).
  const bool restores = at_start && at_start->kind == Command::Kind::Restore;
  const std::uint64_t floor_step = restores ? at_start->moment.step : 0;
  std::uint64_t step = 0;
  FakeClock clock(0, [&](std::int64_t wake) {
    while (auto r = rt->next_record()) {
      if (const auto* s = std::get_if<StepRecord>(&*r)) step = s->step;
      out.push_back(*r);
    }
    rt->set_inputs(inputs_of(base, std::max(step, floor_step) + 1));
    return wake;
  });
  fdm::rt::Runtime runtime(std::move(sim), config(end_step), &clock);
  rt = &runtime;
  runtime.set_inputs(inputs_of(base, floor_step + 1));
  if (at_start) runtime.send(*at_start);
  runtime.start();
  runtime.join();
  while (auto r = runtime.next_record()) out.push_back(*r);
  return out;
}

fdm::record::Recording recording_of(const fdm::record::RecordingHeader& h, const std::vector<StreamRecord>& records) {
  fdm::record::MemorySink sink;
  fdm::record::RecordingWriter w(sink, h);
  for (const auto& r : records) w.add(r);
  w.seal();
  return fdm::record::parse_recording(sink.bytes(), "moment.flrec");
}

std::vector<StepRecord> steps_of(const std::vector<StreamRecord>& records) {
  std::vector<StepRecord> out;
  for (const auto& r : records)
    if (const auto* s = std::get_if<StepRecord>(&r)) out.push_back(*s);
  return out;
}

bool same_bits(const fdm::rt::PlainState& a, const fdm::rt::PlainState& b) {
  return a.component_count == b.component_count && std::memcmp(&a.pos_ecef_m, &b.pos_ecef_m, sizeof a.pos_ecef_m) == 0 &&
         std::memcmp(&a.att_ecef_wxyz, &b.att_ecef_wxyz, sizeof a.att_ecef_wxyz) == 0 &&
         std::memcmp(&a.vel_body_mps, &b.vel_body_mps, sizeof a.vel_body_mps) == 0 &&
         std::memcmp(&a.omega_body_rps, &b.omega_body_rps, sizeof a.omega_body_rps) == 0 &&
         std::memcmp(a.components.data(), b.components.data(), a.component_count * sizeof(double)) == 0;
}

TEST(Moment, CaptureHoldsEveryInternalStateOfTheC172) {
  const Flight& f = flight();
  fdm::Simulation sim = f.start();
  for (int i = 0; i < 400; ++i) sim.step(inputs_of(f.scenario.controls, static_cast<std::uint64_t>(i)));
  fdm::rt::Moment m;
  ASSERT_TRUE(fdm::rt::capture(sim, {}, m));
  EXPECT_EQ(m.step, 400u);
  EXPECT_EQ(m.discrete_count, sim.vehicle().discrete_state_count());
  // Three legs of twelve (anchor, set, slipping, the ground's plane: fdm/ground_plane.h), two
  // half-wings of seven (the ground's plane), the engine, and the flap actuator (driven, position).
  EXPECT_EQ(m.discrete_count, 53u);
  EXPECT_EQ(m.tank_count, 2u);
  EXPECT_EQ(m.fuel_kg[0], sim.fuel_kg()[0]);
  EXPECT_LT(m.fuel_kg[0] + m.fuel_kg[1], f.start().fuel_total_kg());  // it burnt fuel
  EXPECT_TRUE(fdm::rt::misfit(sim, m).empty());
  m.discrete_count = 52;
  EXPECT_NE(fdm::rt::misfit(sim, m).find("52 discrete component states, the vehicle 53"), std::string::npos);
}

// A moment carries the fuel, not the mass properties: restoring recomputes them from the fuel,
// which is exact only if a simulation's mass always is the vehicle's mass with its fuel, to the
// bit (it is computed so after every burn, and at the start from the same tank contents).
TEST(Moment, TheMassPropertiesFollowFromTheFuelToTheBit) {
  const Flight& f = flight();
  fdm::Simulation sim = f.start();
  auto same = [](const fdm::MassProperties& a, const fdm::MassProperties& b) {
    return std::memcmp(&a.mass_kg, &b.mass_kg, sizeof a.mass_kg) == 0 &&
           std::memcmp(a.first_moment_kgm.data(), b.first_moment_kgm.data(), 3 * sizeof(double)) == 0 &&
           std::memcmp(a.inertia_kgm2.data(), b.inertia_kgm2.data(), 9 * sizeof(double)) == 0 &&
           std::memcmp(a.generalized_mass_inverse.data(), b.generalized_mass_inverse.data(), 36 * sizeof(double)) == 0;
  };
  EXPECT_TRUE(same(sim.mass(), sim.vehicle().mass_with_fuel(sim.fuel_kg()))) << "at the start";
  for (std::uint64_t i = 0; i < 500; ++i) {
    sim.step(inputs_of(f.scenario.controls, i));
    if (i % 50 == 49) {
      ASSERT_TRUE(same(sim.mass(), sim.vehicle().mass_with_fuel(sim.fuel_kg()))) << "step " << i;
    }
  }
  EXPECT_LT(sim.fuel_total_kg(), f.start().fuel_total_kg());  // it did burn
}

// The recorded take-off, restored at frame k on a runtime that had flown elsewhere, goes on
// with the same inputs to the same states as the recording, bit for bit.
TEST(Moment, TakingControlAtARecordedFrameFliesTheRecordedFlight) {
  const Flight& f = flight();
  const std::uint64_t kEnd = 700, kAt = 520;
  const auto cfg = config(kEnd);
  const fdm::record::Recording rec = recording_of(f.header(cfg), fly(f.start(), f.scenario.controls, kEnd));
  ASSERT_EQ(rec.frames.size(), kEnd + 1);
  const fdm::record::MomentAt at = fdm::record::moment_at(rec, f.start(), kAt);
  ASSERT_TRUE(at.moment) << at.error;
  EXPECT_EQ(at.moment->step, kAt);

  // Another simulation of the same aircraft (it stood still elsewhere) takes the moment over
  // through the command queue, then flies the recorded inputs of the steps after it.
  fdm::Simulation other = f.start();
  for (int i = 0; i < 30; ++i) other.step();
  const std::vector<StepRecord> flown =
      steps_of(fly(std::move(other), f.scenario.controls, kEnd, Command::restore(*at.moment)));
  std::size_t compared = 0;
  for (const StepRecord& s : flown) {
    if (s.step <= kAt) continue;  // the starting state of the second runtime, before the restore
    const fdm::record::Frame& want = rec.frames[s.step];
    ASSERT_TRUE(same_bits(s.state, rec.state(want))) << "step " << s.step;
    ++compared;
  }
  EXPECT_EQ(compared, kEnd - kAt);
}

TEST(Moment, AMomentOfAnotherVehicleIsRejected) {
  const Flight& f = flight();
  fdm::rt::Moment m;
  ASSERT_TRUE(fdm::rt::capture(f.start(), {}, m));
  m.tank_count = 1;
  fdm::Simulation sim = f.start();
  EXPECT_THROW(fdm::rt::restore(sim, m), std::invalid_argument);
  std::vector<StreamRecord> records = fly(f.start(), f.scenario.controls, 5, Command::restore(m));
  std::size_t rejected = 0;
  for (const auto& r : records)
    if (const auto* c = std::get_if<fdm::rt::CommandRecord>(&r); c && c->kind == Command::Kind::Restore)
      rejected += c->accepted ? 0 : 1;
  EXPECT_EQ(rejected, 1u);
}

// The recorder joins a flight under way (as the window's record button does): the file starts
// with the complete moment it joined at, and re-simulates bit for bit from there.
TEST(Moment, ARecordingStartedInMidFlightVerifies) {
  const Flight& f = flight();
  const std::uint64_t kEnd = 1500;
  struct SharedSink final : fdm::record::Sink {
    explicit SharedSink(std::vector<std::uint8_t>& out) : out_(out) {}
    bool write(std::span<const std::uint8_t> b) override {
      out_.insert(out_.end(), b.begin(), b.end());
      return true;
    }
    std::string error() const override { return {}; }
    std::vector<std::uint8_t>& out_;
  };
  std::vector<std::uint8_t> bytes;  // written by the recorder thread, read after it stopped
  // The fake clock lets the FDM thread run flat out, except that it waits at step 200 until the
  // recorder has joined (else it might finish first); the ring holds the whole flight, so
  // nothing is lost whenever the recorder drains it.
  fdm::rt::Runtime* runtime = nullptr;
  std::atomic<bool> joined{false};
  FakeClock clock(0, [&](std::int64_t wake) {
    if (runtime->snapshot().step >= 200)
      while (!joined.load()) std::this_thread::yield();
    return wake;
  });
  const auto cfg = config(kEnd);
  fdm::rt::Runtime rt(f.start(), cfg, &clock);
  runtime = &rt;
  rt.set_inputs(inputs_of(f.scenario.controls, 7));
  rt.start();
  while (rt.snapshot().step < 200) std::this_thread::yield();
  fdm::record::RecorderOptions ro;
  ro.log = [](std::string_view) {};
  fdm::record::Recorder recorder(rt, f.header(cfg), std::make_unique<SharedSink>(bytes), ro);
  recorder.start();
  joined = true;
  rt.join();
  recorder.stop();
  ASSERT_EQ(recorder.status(), fdm::record::Recorder::Status::Stopped);
  const fdm::record::Recording rec = fdm::record::parse_recording(bytes, "mid.flrec");
  ASSERT_FALSE(rec.moments.empty());
  ASSERT_FALSE(rec.frames.empty());
  EXPECT_GT(rec.frames.front().serial, 0u) << "the recorder was to join in mid-flight";
  EXPECT_EQ(rec.moments.front().serial, rec.frames.front().serial);
  EXPECT_EQ(rec.frames.back().serial, kEnd);
  const auto result = fdm::record::resimulate(rec, f.start());
  EXPECT_TRUE(result.identical()) << result.incomplete
                                  << (result.divergence ? " diverged at " + result.divergence->variable : "");
  EXPECT_EQ(result.frames_checked, rec.frames.size());
}

// Without the moment (a version 1 file started in mid-flight) re-simulation says why it cannot.
TEST(Moment, AMidFlightRecordingWithoutItsMomentSaysWhy) {
  const Flight& f = flight();
  std::vector<StreamRecord> records = fly(f.start(), f.scenario.controls, 60);
  std::erase_if(records, [](const StreamRecord& r) {
    return std::holds_alternative<fdm::rt::MomentRecord>(r) || std::visit([](const auto& x) { return x.serial; }, r) < 20;
  });
  const fdm::record::Recording rec = recording_of(f.header(config(60)), records);
  const auto result = fdm::record::resimulate(rec, f.start());
  EXPECT_FALSE(result.identical());
  EXPECT_NE(result.incomplete.find("holds no complete moment"), std::string::npos) << result.incomplete;
}

}  // namespace
