// The process the SIGKILL test kills: it flies the test body in real time on the FDM thread,
// records it to FILE, and keeps the latest integrated step in PROGRESS (an 8-byte file mapped
// shared with the test) so the test knows how far the flight had got when it killed it.
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>

#include "fdm/record/recorder.h"
#include "test_bodies.h"

int main(int argc, char** argv) {
  if (argc != 3) return std::fprintf(stderr, "usage: kill_child FILE PROGRESS\n"), 2;
  const int fd = ::open(argv[2], O_RDWR);
  void* map = fd < 0 ? MAP_FAILED : ::mmap(nullptr, 8, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  if (map == MAP_FAILED) return std::perror(argv[2]), 2;
  auto* progress = static_cast<std::atomic<std::uint64_t>*>(map);

  fdm::rt::RuntimeConfig cfg;
  cfg.realtime_priority = false;
  cfg.record_capacity = 4096;
  cfg.log = [](std::string_view) {};
  fdm::rt::Runtime rt(flightsim::test::simulation(flightsim::test::vehicle("kill test body", 2.0)), cfg);
  fdm::record::RecordingHeader h;
  h.aircraft = "kill test body";
  fdm::record::Recorder rec(rt, h, std::make_unique<fdm::record::FileSink>(argv[1]));
  rec.start();
  rt.start();
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);  // if nobody kills it
  while (std::chrono::steady_clock::now() < give_up) {
    progress->store(rt.snapshot().step, std::memory_order_release);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return 1;
}
