#pragma once
// The frames of a streamed recording (open_recording): an index of the chunks that hold frames,
// made by the one scan of the file, and a small cache of decoded chunks. Memory is the index
// (one entry per chunk: 64 bytes for about a second of flight) plus at most kCachedChunks chunks.
//
// Threads: any thread may call any member (a mutex guards the cache; reads use pread).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <vector>

#include "fdm/record/recording.h"

namespace fdm::record {

namespace detail {
class ByteSource;
}

class FrameStore {
 public:
  /// Enough for the player's two neighbouring frames across a chunk boundary, a sequential
  /// walk (export, verify) and a second reader (taking control) at once.
  static constexpr std::size_t kCachedChunks = 4;

  /// One chunk that holds frames, as the scan found it (CRC checked, decoded).
  struct Chunk {
    std::uint64_t offset = 0;       // of the chunk header in the file
    std::uint32_t payload_bytes = 0;
    std::uint32_t records = 0;
    std::uint32_t crc = 0;
    std::uint32_t frames = 0;
    std::uint64_t first_frame = 0;  // index of its first frame in the recording
    std::uint64_t first_serial = 0, last_serial = 0;
    bool after_frame = false;       // what the chunk was decoded against (chunk_decoder.h)
    std::uint64_t serial_before = 0;
  };

  FrameStore(std::unique_ptr<detail::ByteSource> source, std::filesystem::path name);
  ~FrameStore();
  FrameStore(const FrameStore&) = delete;
  FrameStore& operator=(const FrameStore&) = delete;

  /// During the scan, in file order.
  void add(const Chunk& c) { chunks_.push_back(c); }

  std::size_t frame_count() const;
  std::uint64_t first_serial() const { return chunks_.front().first_serial; }
  std::uint64_t last_serial() const { return chunks_.back().last_serial; }
  Frame frame(std::size_t i) const;
  std::size_t frame_at_serial(std::uint64_t serial) const;

  std::size_t chunk_count() const { return chunks_.size(); }
  /// Chunks decoded since the scan, and held now (tests, benchmarks).
  std::uint64_t decodes() const;
  std::size_t cached() const;

 private:
  struct Cached {
    std::size_t chunk = 0;
    std::uint64_t used = 0;
    std::vector<Frame> frames;
  };
  // Frame `at` of chunk `c`, decoding the chunk if it is not cached.
  Frame frame_in(std::size_t c, std::size_t at) const;
  const std::vector<Frame>& frames_of(std::size_t c) const;  // with mutex_ held
  std::vector<Frame> decode(std::size_t c) const;

  std::unique_ptr<detail::ByteSource> source_;
  std::filesystem::path name_;
  std::vector<Chunk> chunks_;
  mutable std::mutex mutex_;
  mutable std::vector<Cached> cache_;
  mutable std::uint64_t tick_ = 0, decodes_ = 0;
};

}  // namespace fdm::record
