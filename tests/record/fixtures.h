#pragma once
// Shared by the recording tests: a header, a synthetic stream of records with every kind of
// record and a state that changes in every field, and exact (bitwise) comparisons.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include "fdm/record/format.h"
#include "fdm/record/recording.h"
#include "fdm/record/sink.h"
#include "fdm/record/writer.h"

namespace flightsim::test {

inline fdm::record::RecordingHeader sample_header() {
  fdm::record::RecordingHeader h;
  h.aircraft = "test body";
  h.vehicle_file = "/nowhere/aircraft.xml";
  h.vehicle_crc32 = 0xDEADBEEF;
  h.vehicle_bytes = 1234;
  h.scenario = "synthetic";
  h.scenario_file = "/nowhere/scenario.xml";
  h.earth = fdm::EarthKind::RoundRotating;
  h.isa_offset_K = 10.0;
  h.wind = {{0.0, {1.0, 2.0, 0.0}}, {1000.0, {5.0, -3.0, 0.5}}};
  h.initial.latitude_rad = 0.6;
  h.initial.height_m = 3000.0;
  h.initial.has_airspeed = true;
  h.initial.airspeed_mps = 50.0;
  h.step_s = 0.01;
  h.frame_s = 0.02;
  h.output_interval_s = 0.1;
  h.start_unix_ns = 1'765'000'000'000'000'000;
  return h;
}

/// Step k of a synthetic flight: every state field and some controls change with k.
inline fdm::rt::StepRecord synthetic_step(std::uint64_t k) {
  fdm::rt::StepRecord s;
  s.serial = k;
  s.step = k;
  const double x = static_cast<double>(k);
  s.inputs.pitch = (k / 10) * 0.01;  // changes every 10 steps: exercises the delta coding
  s.inputs.throttle = 0.7;
  s.inputs.magnetos = static_cast<int>(k % 4);
  s.inputs.parking_brake = k % 7 == 0;
  s.state.pos_ecef_m = {6.4e6 + x, 1e3 * x, -2e3 + 0.1 * x};
  const double a = 0.001 * x;
  s.state.att_ecef_wxyz = {std::cos(a), std::sin(a), 0.0, 0.0};
  s.state.vel_body_mps = {50.0 + 1e-3 * x, 0.1, -1.0 / (1.0 + x)};
  s.state.omega_body_rps = {0.01 * x, -0.02, 1e-300 * x};
  s.state.component_count = 2;
  s.state.components[0] = 200.0 + x;
  s.state.components[1] = -x;
  return s;
}

/// A flight of `n` steps with a reset after step n/2 (the step count starts again), a command
/// of every kind, an event and a fault.
inline std::vector<fdm::rt::StreamRecord> synthetic_stream(std::uint64_t n) {
  std::vector<fdm::rt::StreamRecord> out;
  for (std::uint64_t k = 0; k <= n; ++k) {
    fdm::rt::StepRecord s = synthetic_step(k);
    if (k > n / 2) s.step = k - n / 2;
    out.emplace_back(s);
    if (k == 3) {
      fdm::rt::CommandRecord c;
      c.serial = k;
      c.kind = fdm::rt::Command::Kind::SetFreezes;
      c.freezes.attitude = true;
      out.emplace_back(c);
      out.emplace_back(fdm::rt::EventRecord{k, fdm::rt::Event{fdm::rt::EventKind::OverG, 0.03, 4.5, 3.8}});
    }
    if (k == n / 2) {
      fdm::rt::CommandRecord c;
      c.serial = k;
      c.kind = fdm::rt::Command::Kind::Reposition;
      c.initial.height_m = 1500.0;
      std::snprintf(c.vehicle_name.data(), c.vehicle_name.size(), "%s", "unused");
      out.emplace_back(c);
    }
  }
  fdm::rt::FaultRecord f;
  f.serial = n;
  std::snprintf(f.fault.variable.data(), f.fault.variable.size(), "%s", "vel_body_mps.x");
  f.fault.value = 1e5;
  f.fault.inputs.throttle = 0.9;
  out.emplace_back(f);
  return out;
}

/// The bytes of a recording of `records`, with a chunk sealed after every `per_chunk` records
/// and an end record; `chunk_starts` receives the offset of every chunk.
inline std::vector<std::uint8_t> encode(const std::vector<fdm::rt::StreamRecord>& records, std::size_t per_chunk,
                                        std::vector<std::size_t>* chunk_starts = nullptr, bool end = true) {
  fdm::record::MemorySink sink;
  fdm::record::RecordingWriter w(sink, sample_header());
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (i % per_chunk == 0) {
      EXPECT_TRUE(w.seal());
      if (chunk_starts) chunk_starts->push_back(sink.bytes().size());
    }
    w.add(records[i]);
  }
  if (end) w.add(fdm::record::EndRecord{records.empty() ? 0 : std::visit([](const auto& r) { return r.serial; }, records.back()), 0});
  EXPECT_TRUE(w.seal());
  return sink.bytes();
}

/// Bitwise equality of doubles (so -0.0 differs from 0.0), field by field (no padding bytes).
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
template <std::size_t N>
bool same_bits(const std::array<double, N>& a, const std::array<double, N>& b) {
  return std::memcmp(a.data(), b.data(), N * sizeof(double)) == 0;
}
inline bool same_controls(const fdm::Controls& a, const fdm::Controls& b) {
  return same_bits(a.pitch, b.pitch) && same_bits(a.roll, b.roll) && same_bits(a.yaw, b.yaw) &&
         same_bits(a.throttle, b.throttle) && same_bits(a.mixture, b.mixture) && same_bits(a.collective, b.collective) &&
         same_bits(a.brake_left, b.brake_left) && same_bits(a.brake_right, b.brake_right) &&
         same_bits(a.flaps, b.flaps) && same_bits(a.pitch_trim, b.pitch_trim) && a.parking_brake == b.parking_brake &&
         a.magnetos == b.magnetos && a.starter == b.starter;
}
inline bool same_state(const fdm::rt::PlainState& a, const fdm::rt::PlainState& b) {
  return same_bits(a.pos_ecef_m, b.pos_ecef_m) && same_bits(a.att_ecef_wxyz, b.att_ecef_wxyz) &&
         same_bits(a.vel_body_mps, b.vel_body_mps) && same_bits(a.omega_body_rps, b.omega_body_rps) &&
         a.component_count == b.component_count &&
         std::memcmp(a.components.data(), b.components.data(), a.component_count * sizeof(double)) == 0;
}

/// The frame a step record should read back as.
inline bool frame_equals(const fdm::record::Recording& rec, const fdm::record::Frame& f, const fdm::rt::StepRecord& s) {
  const fdm::rt::PlainState st = rec.state(f);
  return f.serial == s.serial && f.step == s.step && same_controls(f.inputs, s.inputs) && same_state(st, s.state);
}

/// A fresh directory under the test's temporary folder.
inline std::filesystem::path temp_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("flightsim-record-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace flightsim::test
