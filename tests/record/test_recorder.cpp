// The recorder thread against a live Runtime: every step recorded, a SIGKILL loses at most the
// last flush interval, and a write error stops the recording but not the flight.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <mutex>
#include <thread>

#include "fake_clock.h"
#include "fdm/record/recorder.h"
#include "fixtures.h"
#include "test_bodies.h"

extern char** environ;

namespace {

using namespace std::chrono_literals;
using fdm::record::Recorder;
using fdm::rt::Command;
using fdm::rt::RunState;
using fdm::rt::Runtime;

fdm::rt::RuntimeConfig config(std::uint64_t end_step) {
  fdm::rt::RuntimeConfig c;
  c.realtime_priority = false;
  c.record_capacity = 8192;  // room for the whole test flight: nothing can be lost however slow the recorder
  c.end_step = end_step;
  c.log = [](std::string_view) {};
  return c;
}

// Collects the recorder's messages (it logs from its own thread).
struct Log {
  std::mutex m;
  std::vector<std::string> lines;
  std::function<void(std::string_view)> sink() {
    return [this](std::string_view l) {
      std::lock_guard g(m);
      lines.emplace_back(l);
    };
  }
};

void wait_until_stopped(const Runtime& rt) {
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (rt.snapshot().run_state != RunState::Stopped && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(1ms);
}

// A flight on a fake clock (as fast as the CPU allows) with commands before and during it:
// every step is in the file, with the inputs, and the final state is the runtime's, bit for bit.
TEST(Recorder, RecordsEveryStepWithItsInputsAndTheCommands) {
  const auto dir = flightsim::test::temp_dir("every-step");
  flightsim::test::FakeClock clock;
  Runtime rt(flightsim::test::simulation(flightsim::test::vehicle("body", 2.0)), config(400), &clock);
  fdm::Controls in;
  in.throttle = 0.25;
  rt.set_inputs(in);
  ASSERT_TRUE(rt.send(Command::time_acceleration(8.0)));
  fdm::record::RecorderOptions opt;
  opt.poll_interval_s = 0.001;
  Recorder rec(rt, flightsim::test::sample_header(), std::make_unique<fdm::record::FileSink>(dir / "f.flrec"), opt);
  rec.start();
  rt.start();
  wait_until_stopped(rt);
  rt.join();
  rec.stop();
  EXPECT_EQ(rec.status(), Recorder::Status::Stopped);

  const auto r = fdm::record::read_recording(dir / "f.flrec");
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  ASSERT_EQ(r.frames.size(), 401u);  // the start and 400 steps
  EXPECT_TRUE(r.contiguous());
  EXPECT_EQ(r.frames.front().serial, 0u);
  EXPECT_EQ(r.frames.back().step, 400u);
  EXPECT_EQ(r.frames.back().inputs.throttle, 0.25);
  ASSERT_TRUE(r.end.has_value());
  EXPECT_EQ(r.end->lost_records, 0u);
  ASSERT_EQ(r.commands.size(), 1u);  // the end step stops the thread without a command
  EXPECT_EQ(r.commands.front().kind, Command::Kind::SetTimeAcceleration);
  EXPECT_EQ(r.commands.front().value, 8.0);
  EXPECT_EQ(r.commands.front().serial, 0u);
  EXPECT_TRUE(flightsim::test::same_state(r.state(r.frames.back()), fdm::rt::to_plain(rt.simulation().state())));
  EXPECT_EQ(rec.bytes_written(), std::filesystem::file_size(dir / "f.flrec"));
  std::filesystem::remove_all(dir);
}

// A process recording in real time is killed with SIGKILL: the file reads (with a warning that
// it was not closed), its frames run without a gap from the start, and it lost at most one
// second of flight. The recorder writes a chunk every 0.5 s, so the bound has 0.5 s of margin
// for a loaded machine; the child's progress is read within 2 ms of the kill.
TEST(Recorder, ASigkillLosesAtMostTheLastSecond) {
  const auto dir = flightsim::test::temp_dir("sigkill");
  const auto file = dir / "killed.flrec", progress = dir / "progress";
  { std::ofstream(progress, std::ios::binary).write("\0\0\0\0\0\0\0\0", 8); }
  const int fd = ::open(progress.c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  void* map = ::mmap(nullptr, 8, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  ASSERT_NE(map, MAP_FAILED);
  auto* step = static_cast<std::atomic<std::uint64_t>*>(map);

  std::string child = FLIGHTSIM_KILL_CHILD, a1 = file.string(), a2 = progress.string();
  char* argv[] = {child.data(), a1.data(), a2.data(), nullptr};
  pid_t pid = 0;
  ASSERT_EQ(::posix_spawn(&pid, child.c_str(), nullptr, nullptr, argv, environ), 0);
  // Let it fly 1.5 s of simulated time (at least two chunks written), however long that takes.
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (step->load(std::memory_order_acquire) < 150 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(5ms);
  ::kill(pid, SIGKILL);
  const std::uint64_t at_kill = step->load(std::memory_order_acquire);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ::munmap(map, 8);
  ::close(fd);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  ASSERT_GE(at_kill, 150u);

  const auto r = fdm::record::read_recording(file);
  EXPECT_FALSE(r.end.has_value());
  ASSERT_FALSE(r.warnings.empty());
  ASSERT_FALSE(r.frames.empty());
  EXPECT_EQ(r.frames.front().serial, 0u);
  EXPECT_TRUE(r.contiguous());
  EXPECT_EQ(r.bad_chunks, 0u);
  const std::uint64_t lost = at_kill - r.frames.back().step;
  EXPECT_LE(static_cast<double>(lost) * flightsim::test::kStep, 1.0) << "lost " << lost << " steps";
  std::filesystem::remove_all(dir);
}

// Fails after `limit` bytes, like a disk that fills up in mid-flight.
class FillingSink final : public fdm::record::Sink {
 public:
  explicit FillingSink(std::size_t limit) : limit_(limit) {}
  bool write(std::span<const std::uint8_t> b) override {
    if (written_ + b.size() > limit_) return false;
    written_ += b.size();
    return true;
  }
  std::string error() const override { return "test.flrec: cannot write: No space left on device"; }

 private:
  std::size_t limit_, written_ = 0;
};

// The recorder fails with `sink`: one clear message, status Failed, and the flight reaches its end.
void expect_recording_stops_and_flight_goes_on(std::unique_ptr<fdm::record::Sink> sink, const std::string& expected) {
  flightsim::test::FakeClock clock;
  Runtime rt(flightsim::test::simulation(flightsim::test::vehicle("body", 2.0)), config(3000), &clock);
  Log log;
  fdm::record::RecorderOptions opt;
  opt.log = log.sink();
  opt.flush_interval_s = 0.0;  // a chunk per poll: the failure comes early in the flight
  opt.poll_interval_s = 0.001;
  Recorder rec(rt, flightsim::test::sample_header(), std::move(sink), opt);
  rec.start();
  rt.start();
  wait_until_stopped(rt);
  rt.join();
  rec.stop();
  EXPECT_EQ(rec.status(), Recorder::Status::Failed);
  EXPECT_NE(rec.error().find(expected), std::string::npos) << rec.error();
  ASSERT_EQ(log.lines.size(), 1u);
  EXPECT_NE(log.lines[0].find("recording stopped: "), std::string::npos) << log.lines[0];
  EXPECT_NE(log.lines[0].find(expected), std::string::npos) << log.lines[0];
  EXPECT_EQ(rt.snapshot().step, 3000u);  // the flight went on to its end
}

TEST(Recorder, AnUnwritablePathStopsTheRecordingNotTheFlight) {
  expect_recording_stops_and_flight_goes_on(std::make_unique<fdm::record::FileSink>("/nonexistent-dir/f.flrec"),
                                            "/nonexistent-dir/f.flrec: cannot create: No such file or directory");
}

TEST(Recorder, AFullDiskStopsTheRecordingNotTheFlight) {
  // /dev/full: every write fails with ENOSPC, as on a full disk.
  expect_recording_stops_and_flight_goes_on(std::make_unique<fdm::record::FileSink>("/dev/full"),
                                            "/dev/full: cannot write: No space left on device");
}

TEST(Recorder, ADiskThatFillsInMidFlightStopsTheRecordingNotTheFlight) {
  expect_recording_stops_and_flight_goes_on(std::make_unique<FillingSink>(20'000), "No space left on device");
}

}  // namespace
