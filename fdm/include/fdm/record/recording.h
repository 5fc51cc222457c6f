#pragma once
// A recording read back into memory, and the reader.
//
// The reader's contract (fuzzed: tests/fuzz/fuzz_recording.cpp): for any bytes it returns a
// Recording or throws fdm::FileError naming the file. A file that is not a recording, or of an
// unknown version, or whose header is damaged, is an error. Damage after the header is not:
// a chunk with a bad CRC (or that does not decode) is skipped with a warning naming its offset,
// and a file cut short plays up to its last whole chunk with a warning.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fdm/record/format.h"

namespace fdm::record {

/// One recorded step, compact: the component states live in Recording::components.
struct Frame {
  std::uint64_t serial = 0;
  std::uint64_t step = 0;
  Controls inputs;
  std::array<double, 3> pos_ecef_m{};
  std::array<double, 4> att_ecef_wxyz{1.0, 0.0, 0.0, 0.0};
  std::array<double, 3> vel_body_mps{};
  std::array<double, 3> omega_body_rps{};
  std::uint32_t components_begin = 0;
  std::uint8_t component_count = 0;
};

struct Recording {
  std::filesystem::path file;
  std::uint64_t file_bytes = 0;
  RecordingHeader header;
  std::vector<Frame> frames;           // in recorded order (serials increase)
  std::vector<double> components;
  std::vector<rt::CommandRecord> commands;
  std::vector<rt::EventRecord> events;
  std::vector<rt::FaultRecord> faults;
  std::vector<rt::MomentRecord> moments;  // complete moments (version 2): where the recording starts, restores
  /// Commands, events, faults and moments together, in the order they happened (re-simulation needs the
  /// order of a fault and the commands at the same step).
  std::vector<rt::StreamRecord> log;
  std::optional<EndRecord> end;        // the recorder closed the file normally
  std::uint64_t chunks = 0;            // whole chunks read
  std::uint64_t bad_chunks = 0;        // skipped (bad CRC or undecodable)
  bool truncated = false;              // the file ends inside a chunk
  std::vector<std::string> warnings;   // one line each, naming the file and the offset

  rt::PlainState state(const Frame& f) const;
  RigidBodyState rigid_body_state(const Frame& f) const { return rt::from_plain(state(f)); }
  /// Recorded time from the first frame to the last (steps integrated times the step).
  double duration_s() const;
  /// Time of a serial on the recording's timeline (0 at the first frame).
  double timeline_s(std::uint64_t serial) const;
  /// True when every step between the first frame and the last is there.
  bool contiguous() const;
};

Recording parse_recording(std::span<const std::uint8_t> bytes, const std::filesystem::path& name);
/// Throws FileError when the file cannot be read.
Recording read_recording(const std::filesystem::path& file);

}  // namespace fdm::record
