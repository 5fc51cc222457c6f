#pragma once
// One chunk's payload decoded on its own (docs/recording.md): by the scan that indexes or reads
// a recording, and again on demand by the streamed reader (frame_store.cpp), with the same result.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fdm/record/bytes.h"
#include "fdm/record/recording.h"

namespace fdm::record::detail {

/// What a chunk is checked against: the last frame of the chunks before it.
struct ChunkContext {
  bool have_frame = false;
  std::uint64_t last_serial = 0;
};

/// A chunk's records, decoded in full before anything goes into the recording, so that a chunk
/// that fails half-way adds nothing.
struct ChunkContents {
  std::vector<Frame> frames;
  std::vector<rt::CommandRecord> commands;
  std::vector<rt::EventRecord> events;
  std::vector<rt::FaultRecord> faults;
  std::vector<rt::MomentRecord> moments;
  std::vector<rt::StreamRecord> log;
  std::optional<EndRecord> end;
};

/// Throws DecodeError when the payload does not hold `count` well-formed records that follow `ctx`.
ChunkContents decode_chunk(std::span<const std::uint8_t> payload, std::uint32_t count, ChunkContext ctx);

/// Where the reader's bytes come from: a file or bytes in memory.
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  virtual std::uint64_t size() const = 0;
  /// The `n` bytes at `at` (at + n <= size()) into `out` (resized to n). Throws FileError.
  virtual void read(std::uint64_t at, std::size_t n, std::vector<std::uint8_t>& out) const = 0;
};

/// Throws FileError when the file cannot be opened.
std::unique_ptr<ByteSource> file_source(const std::filesystem::path& file);
/// Over `bytes` (not copied: they must outlive the source).
std::unique_ptr<ByteSource> span_source(std::span<const std::uint8_t> bytes);
std::unique_ptr<ByteSource> owned_source(std::vector<std::uint8_t> bytes);

std::string hex(std::uint32_t v);
/// The little-endian u32 at `at` in `b`.
std::uint32_t le32(std::span<const std::uint8_t> b, std::size_t at);

}  // namespace fdm::record::detail
