#pragma once
// A recording read back, and the reader: in memory (parse_recording, read_recording) or streamed
// from its file (open_recording), where only an index of the chunks and the sparse records
// (commands, events, faults, moments) stay in memory and the frames are decoded chunk by chunk
// on demand into a small cache (docs/recording.md, "Reading").
//
// The reader's contract (fuzzed: tests/fuzz/fuzz_recording.cpp): for any bytes it returns a
// Recording or throws fdm::FileError naming the file. A file that is not a recording, or of an
// unknown version, or whose header is damaged, is an error. Damage after the header is not:
// a chunk with a bad CRC (or that does not decode) is skipped with a warning naming its offset,
// and a file cut short plays up to its last whole chunk with a warning.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fdm/record/format.h"

namespace fdm::record {

/// One recorded step.
struct Frame {
  std::uint64_t serial = 0;
  std::uint64_t step = 0;
  Controls inputs;
  std::array<double, 3> pos_ecef_m{};
  std::array<double, 4> att_ecef_wxyz{1.0, 0.0, 0.0, 0.0};
  std::array<double, 3> vel_body_mps{};
  std::array<double, 3> omega_body_rps{};
  std::uint8_t component_count = 0;
  std::array<double, kMaxComponentStates> components{};  // the first component_count are the state's
};

class FrameStore;  // the streamed frames (reader.cpp)

struct Recording {
  std::filesystem::path file;
  std::uint64_t file_bytes = 0;
  RecordingHeader header;
  /// In recorded order (serials increase). Filled by parse_recording and read_recording; empty
  /// for a streamed recording (open_recording): use frame_count() and frame(i), which serve both.
  std::vector<Frame> frames;
  std::shared_ptr<FrameStore> store;   // the streamed frames; null when `frames` holds them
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

  std::size_t frame_count() const;
  /// Frame `i` (0 <= i < frame_count()), decoded from its chunk if streamed (throws FileError if
  /// the file changed under the reader).
  Frame frame(std::size_t i) const;
  Frame first_frame() const { return frame(0); }
  Frame last_frame() const { return frame(frame_count() - 1); }
  /// Index of the last frame whose serial is `serial` or below (0 if there is none).
  std::size_t frame_at_serial(std::uint64_t serial) const;
  /// Serials of the first and last frames (frame_count() > 0).
  std::uint64_t first_serial() const;
  std::uint64_t last_serial() const;

  static rt::PlainState state(const Frame& f);
  RigidBodyState rigid_body_state(const Frame& f) const { return rt::from_plain(state(f)); }
  /// Recorded time from the first frame to the last (steps integrated times the step).
  double duration_s() const;
  /// Time of a serial on the recording's timeline (0 at the first frame).
  double timeline_s(std::uint64_t serial) const;
  /// True when every step between the first frame and the last is there.
  bool contiguous() const;
};

/// In memory: every frame decoded into Recording::frames.
Recording parse_recording(std::span<const std::uint8_t> bytes, const std::filesystem::path& name);
/// Throws FileError when the file cannot be read.
Recording read_recording(const std::filesystem::path& file);

/// Streamed: the file is scanned once (every chunk's CRC checked and decoded, as parse_recording
/// does, with the same warnings), then its frames are read on demand; memory does not grow with
/// the recording's length. Throws FileError when the file cannot be read.
Recording open_recording(const std::filesystem::path& file);
/// The same over bytes in memory (a copy is kept): the streamed reader without a file (tests, fuzzing).
Recording index_recording(std::span<const std::uint8_t> bytes, const std::filesystem::path& name);

}  // namespace fdm::record
