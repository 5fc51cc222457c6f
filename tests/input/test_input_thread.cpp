// The input thread with SDL virtual joysticks: it publishes the mapped controls, queues the GUI's
// events, reports an unplugged device and resumes it, reports a corrupt mapping file, saves,
// and end to end feeds the FDM runtime's input slot on a running FDM thread. Run under TSan in
// the tsan preset. Nothing asserts timing: each wait polls for an effect with a generous timeout
// that only matters when the effect never comes (a failure).
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <thread>

#include "fdm/rt/runtime.h"
#include "fdm/rt/seqlock.h"
#include "fdm/simulation.h"
#include "flightsim/input/input_thread.h"
#include "virtual_device.h"

namespace {

using namespace flightsim::input;
using namespace std::chrono_literals;
using flightsim::test::SdlJoysticks;
using flightsim::test::VirtualDevice;
namespace fs = std::filesystem;
constexpr auto kTimeout = 10s;

bool wait_for(const std::function<bool()>& done) {
  const auto end = std::chrono::steady_clock::now() + kTimeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

// Pitch of the default stick mapping (dead zone 0.05, expo 0.3) for a raw reading.
double stick_pitch(int raw) {
  const double n = raw >= 0 ? raw / 32767.0 : raw / 32768.0;
  const double x = std::copysign((std::abs(n) - 0.05) / 0.95, n);
  return 0.7 * x + 0.3 * x * x * x;
}

class InputThreadTest : public ::testing::Test {
 protected:
  InputThreadTest() {
    dir = fs::temp_directory_path() /
          ("flightsim-input-thread-" + std::to_string(::getpid()) + "-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~InputThreadTest() override { fs::remove_all(dir); }
  InputConfig config() {
    InputConfig c;
    c.mapping_file = dir / "input.xml";
    c.publish = [this](const fdm::Controls& ctl) { published.store(ctl); };
    return c;
  }
  fs::path dir;
  SdlJoysticks sdl;
  fdm::rt::Seqlock<fdm::Controls> published;
};

TEST_F(InputThreadTest, PublishesControlsAndQueuesEvents) {
  VirtualDevice stick(SDL_JOYSTICK_TYPE_FLIGHT_STICK, 4, 8, 1, "Thread Stick");
  InputThread input(config());
  input.start();
  stick.axis(1, 20000);
  const double expected = stick_pitch(20000);
  ASSERT_TRUE(wait_for([&] { return std::abs(published.load().pitch - expected) < 1e-12; }));
  input.key_down(Key::P);
  input.key_up(Key::P);
  std::optional<ActionEvent> e;
  ASSERT_TRUE(wait_for([&] { return (e = input.next_event()).has_value(); }));
  EXPECT_EQ(e->action, ButtonAction::Pause);
  const InputStatus s = input.status();
  EXPECT_GE(s.cycles, 1u);
  ASSERT_EQ(s.devices.size(), 1u);
  EXPECT_EQ(s.devices[0].info.name, "Thread Stick");
  EXPECT_TRUE(s.mapping_error.empty());
  input.stop();
}

TEST_F(InputThreadTest, UnplugHoldsWarnsAndReplugResumes) {
  auto stick = std::make_unique<VirtualDevice>(SDL_JOYSTICK_TYPE_FLIGHT_STICK, 2, 2, 0, "Thread Stick");
  InputThread input(config());
  input.start();
  stick->axis(1, -20000);
  const double held = stick_pitch(-20000);
  ASSERT_TRUE(wait_for([&] { return std::abs(published.load().pitch - held) < 1e-12; }));
  stick->unplug();
  ASSERT_TRUE(wait_for([&] { return !input.status().warning.empty(); }));
  const std::uint64_t cycles = input.status().cycles;
  ASSERT_TRUE(wait_for([&] { return input.status().cycles > cycles + 5; }));  // several cycles later
  EXPECT_NEAR(published.load().pitch, held, 1e-12);
  EXPECT_NE(input.status().warning.find("Thread Stick"), std::string::npos);

  stick = std::make_unique<VirtualDevice>(SDL_JOYSTICK_TYPE_FLIGHT_STICK, 2, 2, 0, "Thread Stick");
  stick->axis(1, 32767);
  ASSERT_TRUE(wait_for([&] { return std::abs(published.load().pitch - 1.0) < 1e-12; }));
  // The status is published after the controls within the same cycle: wait for it rather than
  // read it once (under TSan the reader saw the cycle between the two).
  EXPECT_TRUE(wait_for([&] { return input.status().warning.empty(); }));
}

TEST_F(InputThreadTest, ACorruptMappingFileIsReportedAndSaveWritesANewOne) {
  std::ofstream(dir / "input.xml") << "<input version=\"1\"><device guid=\"nope\" kind=\"joystick\"/></input>";
  InputThread input(config());
  const InputStatus s = input.status();
  EXPECT_NE(s.mapping_error.find("expected guid = 32 hexadecimal digits"), std::string::npos) << s.mapping_error;
  EXPECT_TRUE(fs::exists(s.mapping_set_aside));
  DeviceMapping m;
  m.guid = std::string(32, 'a');
  m.axes = {{0, AxisAction::Yaw, {}, {}}};
  input.set_mapping(m);
  std::string error;
  ASSERT_TRUE(input.save(&error)) << error;
  const LoadResult back = load_mappings(dir / "input.xml");
  EXPECT_EQ(back.error, "");
  ASSERT_NE(back.mappings.find(m.guid), nullptr);
  EXPECT_EQ(*back.mappings.find(m.guid), m);
}

TEST_F(InputThreadTest, StartValuesArePublishedAndTheLeverModeIsKnown) {
  InputConfig c = config();
  c.levers = LeverKeys::Collective;
  InputThread input(std::move(c));
  EXPECT_EQ(input.levers(), LeverKeys::Collective);
  input.start();
  fdm::Controls start;
  start.collective = 0.45;
  start.throttle = 1.0;  // the R44's twist grip open
  start.parking_brake = true;
  input.set_values(start);
  ASSERT_TRUE(wait_for([&] { return published.load().collective == 0.45; }));
  EXPECT_EQ(published.load().throttle, 1.0);
  EXPECT_TRUE(published.load().parking_brake);
  input.key_down(Key::PageUp);  // the collective moves on from 0.45
  ASSERT_TRUE(wait_for([&] { return published.load().collective > 0.5; }));
  input.key_up(Key::PageUp);
  EXPECT_EQ(published.load().throttle, 1.0);
  input.stop();
  EXPECT_EQ(InputThread(config()).levers(), LeverKeys::Throttle);
}

TEST_F(InputThreadTest, ARateOutOfRangeIsRefused) {
  for (double rate : {0.0, -5.0, 1e9, std::nan("")}) {
    InputConfig c = config();
    c.rate_hz = rate;
    EXPECT_THROW(InputThread{c}, std::invalid_argument) << rate;
  }
}

TEST_F(InputThreadTest, EndToEndAStickMovesTheControlsOfTheRunningFdm) {
  fdm::MassElement body;
  body.name = "body";
  body.mass_kg = 1000.0;
  body.inertia_cm_kgm2 = fdm::inertia_tensor(1000.0, 2000.0, 2500.0, 0.0, 0.0, 0.0);
  auto vehicle = std::make_shared<const fdm::Vehicle>("box", std::vector<fdm::MassElement>{body},
                                                      std::vector<std::unique_ptr<fdm::ForceModel>>{});
  fdm::InitialConditions ic;
  ic.position = {0.6, -2.1, 1000.0};
  fdm::rt::RuntimeConfig rc;
  rc.realtime_priority = false;
  rc.log = [](std::string_view) {};
  fdm::rt::Runtime fdm_thread(fdm::Simulation(vehicle, fdm::Environment{}, ic, 0.01), rc);

  VirtualDevice stick(SDL_JOYSTICK_TYPE_FLIGHT_STICK, 2, 2, 0, "E2E Stick");
  InputConfig c = config();
  c.publish = publish_to(fdm_thread);
  InputThread input(c);
  fdm_thread.start();
  input.start();
  stick.axis(1, 30000);  // stick back: nose up
  const double expected = stick_pitch(30000);
  ASSERT_TRUE(wait_for([&] { return std::abs(fdm_thread.snapshot().controls.pitch - expected) < 1e-12; }));
  input.stop();
  fdm_thread.stop();
}

}  // namespace
