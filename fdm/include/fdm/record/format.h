#pragma once
// The flightsim recording format, version 3 (docs/recording.md): a header, then append-only
// chunks, each with its own CRC-32 and decodable on its own, so a torn or damaged chunk costs
// that chunk only. All fields little-endian; doubles as their exact IEEE-754 bits.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fdm/earth_model.h"
#include "fdm/rt/step.h"
#include "fdm/rt/step_record.h"
#include "fdm/wind.h"

namespace fdm::record {

inline constexpr std::array<std::uint8_t, 8> kMagic{'F', 'L', 'T', 'S', 'R', 'E', 'C', 0x1A};
/// Version 2 adds the moment record (type 6: the complete simulation moment a recording starts
/// from), the Restore and RecordMoment commands and the crash event; version 3 the event kind 6
/// (strut over-travel). Versions 1 and 2 still read.
inline constexpr std::uint16_t kVersion = 3;
inline constexpr std::uint16_t kOldestVersion = 1;
inline constexpr std::size_t kPreambleBytes = 16;      // magic, version, flags, header length
inline constexpr std::uint32_t kMaxHeaderBytes = 1u << 20;
inline constexpr std::uint32_t kChunkTag = 0x4B4E4843;  // "CHNK" in file order
inline constexpr std::size_t kChunkHeaderBytes = 24;   // tag, length, first serial, count, CRC
inline constexpr std::uint32_t kMaxChunkPayload = 16u << 20;

/// What a recording was made of: enough to rebuild the simulation and re-run it.
struct RecordingHeader {
  std::string aircraft;               // the vehicle's name
  std::string vehicle_file;           // as the recorder was given it
  std::uint32_t vehicle_crc32 = 0;    // of the vehicle file's bytes
  std::uint64_t vehicle_bytes = 0;
  std::string scenario;               // name (may be empty: a free flight)
  std::string scenario_file;
  std::uint32_t scenario_crc32 = 0;   // of the scenario file's bytes (its terrain is not in the header)
  std::uint64_t scenario_bytes = 0;
  EarthKind earth = EarthKind::Wgs84Rotating;
  double isa_offset_K = 0.0;
  std::vector<WindProfile::Layer> wind;  // the terrain is the scenario file's (session.h)
  rt::PlainInitialConditions initial;
  double step_s = 0.01;               // integration step
  double frame_s = 0.01;              // wall period of one cycle of the FDM thread
  double output_interval_s = 0.0;     // the scenario's output interval (CSV export), 0: every step
  rt::DivergenceLimits limits;        // the fault limits of the runtime (re-simulation needs them)
  std::int64_t start_unix_ns = 0;     // wall-clock time the recording started
};

enum class RecordType : std::uint8_t { Step = 1, Command = 2, Event = 3, Fault = 4, End = 5, Moment = 6 };

/// Written by a recorder that closed its file normally.
struct EndRecord {
  std::uint64_t serial = 0;        // steps integrated by then
  std::uint64_t lost_records = 0;  // records the runtime could not hand over (recorder too slow)
};

/// Names for people (info, exports, replay marks).
const char* to_string(rt::EventKind k);
const char* to_string(rt::Command::Kind k);

/// The file's first bytes: preamble, header and its CRC-32.
std::vector<std::uint8_t> encode_header(const RecordingHeader& h);

/// Builds one chunk's payload record by record. Steps are delta-coded against the previous
/// step of the same chunk (serial and step count when they go up by one, and the controls that
/// did not change, are left out); every chunk starts afresh, so it decodes on its own.
class ChunkEncoder {
 public:
  void add(const rt::StreamRecord& r);
  void add(const EndRecord& e);
  bool empty() const { return count_ == 0; }
  std::size_t payload_bytes() const { return payload_.size(); }
  /// Appends the chunk (header with CRC, then payload) to `out` and starts a new chunk.
  void finish_into(std::vector<std::uint8_t>& out);

 private:
  void step(const rt::StepRecord& s);
  void note_serial(std::uint64_t serial);
  std::vector<std::uint8_t> payload_;
  std::uint32_t count_ = 0;
  std::uint64_t first_serial_ = 0;
  bool have_step_ = false;
  std::uint64_t serial_ = 0, step_ = 0;
  Controls controls_;
};

}  // namespace fdm::record
