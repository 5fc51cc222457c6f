// Recording costs (docs/recording.md): the hand-off on the FDM thread against a C172 step, the
// encoder's throughput and bytes per frame, reading a one-hour recording, and seeking in it (in
// memory, and streamed from its file as the player opens it now).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <random>

#include "fdm/record/format.h"
#include "fdm/record/frame_store.h"
#include "fdm/record/player.h"
#include "fdm/record/recording.h"
#include "fdm/record/session.h"
#include "fdm/record/sink.h"
#include "fdm/record/writer.h"
#include "fdm/rt/spsc_ring.h"
#include "fdm/vehicle_reader.h"

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

fdm::Simulation c172() {
  fdm::InitialConditions ic;
  ic.position = {37.6 * kDeg, -122.4 * kDeg, 1000.0};
  ic.airspeed_mps = 50.0;
  ic.airspeed_angles.alpha_rad = 3.0 * kDeg;
  fdm::Environment env;
  return fdm::Simulation(fdm::load_vehicle(std::string(FLIGHTSIM_DATA_DIR) + "/aircraft/c172/aircraft.xml"), env, ic, 0.01);
}

fdm::Controls cruise() {
  fdm::Controls c;
  c.throttle = 0.7;
  c.pitch = 0.05;
  return c;
}

// One C172 step: the yardstick of the hand-off below.
void BM_C172Step(benchmark::State& state) {
  fdm::Simulation sim = c172();
  for (auto _ : state) {
    sim.step(cruise());
    if (sim.step_count() % 1000 == 0) sim.reset();  // stay in the flight envelope
    benchmark::DoNotOptimize(sim.state());
  }
}

// What the FDM thread does per step for the recorder (Runtime::record_step): build the
// StepRecord of the state in its slot of the ring (the recorder's pop is outside the timing).
void BM_RecordHandOff(benchmark::State& state) {
  fdm::Simulation sim = c172();
  sim.step(cruise());
  fdm::rt::SpscRing<fdm::rt::StreamRecord> ring(1024);
  std::uint64_t serial = 0;
  for (auto _ : state) {
    const bool ok = ring.push_with([&](fdm::rt::StreamRecord& slot) { fdm::rt::write_step(slot, ++serial, sim); });
    benchmark::DoNotOptimize(ok);
    if ((serial & 511) == 0) {
      state.PauseTiming();
      while (ring.pop()) {
      }
      state.ResumeTiming();
    }
  }
}

// The hand-off as it was before write_step: a new record constructed in the slot every step (the
// variant's emplace zeroes the whole record, all 32 component slots, before the copy). Kept as
// the baseline that BM_RecordHandOff is measured against.
void BM_RecordHandOffConstructing(benchmark::State& state) {
  fdm::Simulation sim = c172();
  sim.step(cruise());
  fdm::rt::SpscRing<fdm::rt::StreamRecord> ring(1024);
  std::uint64_t serial = 0;
  for (auto _ : state) {
    const bool ok = ring.push_with([&](fdm::rt::StreamRecord& slot) {
      auto& r = slot.emplace<fdm::rt::StepRecord>();
      r.serial = ++serial;
      r.step = sim.step_count();
      r.inputs = sim.controls();
      fdm::rt::to_plain(sim.state(), r.state);
    });
    benchmark::DoNotOptimize(ok);
    if ((serial & 511) == 0) {
      state.PauseTiming();
      while (ring.pop()) {
      }
      state.ResumeTiming();
    }
  }
}

// One hour at 100 Hz of a C172 in flight, with the stick moving on three axes every step.
std::vector<fdm::rt::StepRecord> flight(std::size_t frames) {
  fdm::Simulation sim = c172();
  std::vector<fdm::rt::StepRecord> out;
  out.reserve(frames);
  for (std::size_t k = 0; k < frames; ++k) {
    fdm::Controls c = cruise();
    c.pitch += 0.01 * std::sin(0.01 * static_cast<double>(k));
    c.roll = 0.02 * std::sin(0.013 * static_cast<double>(k));
    c.yaw = 0.01 * std::sin(0.007 * static_cast<double>(k));
    if (k) sim.step(c);
    if (sim.step_count() % 3000 == 0) sim.reset();
    out.push_back({k, sim.step_count(), c, fdm::rt::to_plain(sim.state())});
  }
  return out;
}

std::vector<std::uint8_t> encode(const std::vector<fdm::rt::StepRecord>& frames) {
  fdm::record::MemorySink sink;
  fdm::record::RecordingWriter w(sink, {});
  for (std::size_t i = 0; i < frames.size(); ++i) {
    w.add(frames[i]);
    if (i % 50 == 49) w.seal();  // a chunk every 0.5 s of a 100 Hz flight, as the recorder writes them
  }
  w.seal();
  return sink.bytes();
}

// The recorder thread's work: encoding and CRC, per frame; and the bytes each frame takes.
void BM_EncodeFrames(benchmark::State& state) {
  const auto frames = flight(6000);
  std::size_t bytes = 0;
  for (auto _ : state) bytes = encode(frames).size();
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(frames.size()));
  state.counters["bytes_per_frame"] = static_cast<double>(bytes) / static_cast<double>(frames.size());
  state.counters["MB_per_hour_100Hz"] = static_cast<double>(bytes) / static_cast<double>(frames.size()) * 360000.0 / 1e6;
}

const std::vector<std::uint8_t>& one_hour() {
  static const std::vector<std::uint8_t> bytes = encode(flight(360000));
  return bytes;
}

void BM_ReadOneHour(benchmark::State& state) {
  const auto& bytes = one_hour();
  for (auto _ : state) {
    auto r = fdm::record::parse_recording(bytes, "hour.flrec");
    benchmark::DoNotOptimize(r.frames.data());
  }
  state.counters["file_MB"] = static_cast<double>(bytes.size()) / 1e6;
}

// A seek anywhere in the hour: find the frame, interpolate, derive air data and instruments.
void BM_SeekInOneHour(benchmark::State& state) {
  auto rec = std::make_shared<const fdm::record::Recording>(fdm::record::parse_recording(one_hour(), "hour.flrec"));
  fdm::Simulation sim = c172();
  fdm::record::Player p(rec, std::move(sim));
  std::mt19937 gen(1);
  std::uniform_real_distribution<double> t(0.0, p.duration_s());
  for (auto _ : state) p.seek(t(gen));
}

// The hour as a file in the temporary folder (removed at exit).
const std::filesystem::path& one_hour_file() {
  static const struct File {
    std::filesystem::path path = std::filesystem::temp_directory_path() / ("flightsim-bench-hour-" + std::to_string(::getpid()) + ".flrec");
    File() {
      std::ofstream o(path, std::ios::binary);
      o.write(reinterpret_cast<const char*>(one_hour().data()), static_cast<std::streamsize>(one_hour().size()));
    }
    ~File() { std::filesystem::remove(path); }
  } file;
  return file.path;
}

// open_recording: the one scan of the file (every chunk read, CRC-checked and decoded) that
// builds the index; only the index and the sparse records stay.
void BM_OpenOneHour(benchmark::State& state) {
  const auto& file = one_hour_file();
  std::size_t chunks = 0;
  for (auto _ : state) {
    auto r = fdm::record::open_recording(file);
    chunks = r.store->chunk_count();
    benchmark::DoNotOptimize(r.store.get());
  }
  state.counters["chunks"] = static_cast<double>(chunks);
  state.counters["index_kB"] = static_cast<double>(chunks * sizeof(fdm::record::FrameStore::Chunk)) / 1e3;
}

// A seek anywhere in the streamed hour: the chunk found in the index, read from the file and
// decoded (a random seek almost always misses the cache), then the interpolation and air data.
void BM_SeekInOneHourStreamed(benchmark::State& state) {
  auto rec = std::make_shared<const fdm::record::Recording>(fdm::record::open_recording(one_hour_file()));
  fdm::record::Player p(rec, c172());
  std::mt19937 gen(1);
  std::uniform_real_distribution<double> t(0.0, p.duration_s());
  const std::uint64_t decodes = rec->store->decodes();
  for (auto _ : state) p.seek(t(gen));
  state.counters["chunk_decodes_per_seek"] =
      static_cast<double>(rec->store->decodes() - decodes) / static_cast<double>(state.iterations());
}

BENCHMARK(BM_C172Step);
BENCHMARK(BM_RecordHandOff);
BENCHMARK(BM_RecordHandOffConstructing);
BENCHMARK(BM_EncodeFrames)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadOneHour)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_SeekInOneHour)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OpenOneHour)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_SeekInOneHourStreamed)->Unit(benchmark::kMicrosecond);

}  // namespace
