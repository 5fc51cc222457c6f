#include "fdm/record/frame_store.h"

#include <algorithm>

#include "chunk_decoder.h"
#include "fdm/file_error.h"
#include "fdm/record/crc32.h"

namespace fdm::record {

FrameStore::FrameStore(std::unique_ptr<detail::ByteSource> source, std::filesystem::path name)
    : source_(std::move(source)), name_(std::move(name)) {}

FrameStore::~FrameStore() = default;

std::size_t FrameStore::frame_count() const {
  return chunks_.empty() ? 0 : static_cast<std::size_t>(chunks_.back().first_frame + chunks_.back().frames);
}

Frame FrameStore::frame(std::size_t i) const {
  const auto it = std::upper_bound(chunks_.begin(), chunks_.end(), i, [](std::size_t k, const Chunk& c) { return k < c.first_frame; });
  const auto c = static_cast<std::size_t>(it - chunks_.begin()) - 1;  // chunk 0 starts at frame 0
  return frame_in(c, i - chunks_[c].first_frame);
}

std::size_t FrameStore::frame_at_serial(std::uint64_t serial) const {
  const auto it = std::upper_bound(chunks_.begin(), chunks_.end(), serial,
                                   [](std::uint64_t s, const Chunk& c) { return s < c.first_serial; });
  if (it == chunks_.begin()) return 0;
  const auto c = static_cast<std::size_t>(it - chunks_.begin()) - 1;
  std::lock_guard lock(mutex_);
  const auto& f = frames_of(c);
  const auto in = std::upper_bound(f.begin(), f.end(), serial, [](std::uint64_t s, const Frame& fr) { return s < fr.serial; });
  return static_cast<std::size_t>(chunks_[c].first_frame) + static_cast<std::size_t>(in - f.begin()) - 1;
}

std::uint64_t FrameStore::decodes() const {
  std::lock_guard lock(mutex_);
  return decodes_;
}

std::size_t FrameStore::cached() const {
  std::lock_guard lock(mutex_);
  return cache_.size();
}

Frame FrameStore::frame_in(std::size_t c, std::size_t at) const {
  std::lock_guard lock(mutex_);
  return frames_of(c)[at];
}

// Least recently used out when full.
const std::vector<Frame>& FrameStore::frames_of(std::size_t c) const {
  ++tick_;
  for (auto& e : cache_)
    if (e.chunk == c) {
      e.used = tick_;
      return e.frames;
    }
  std::vector<Frame> frames = decode(c);
  if (cache_.size() < kCachedChunks) {
    cache_.push_back({c, tick_, std::move(frames)});
    return cache_.back().frames;
  }
  auto& oldest = *std::min_element(cache_.begin(), cache_.end(), [](const Cached& a, const Cached& b) { return a.used < b.used; });
  oldest = {c, tick_, std::move(frames)};
  return oldest.frames;
}

// The chunk read again and checked against what the scan found: a file rewritten since it was
// opened is an error, not other frames.
std::vector<Frame> FrameStore::decode(std::size_t c) const {
  const Chunk& k = chunks_[c];
  const auto changed = [&] {
    return FileError(name_, 0, "", "the chunk at offset " + std::to_string(k.offset) + " as it was when the recording was opened",
                     "other bytes (the file changed since)");
  };
  if (source_->size() < k.offset + kChunkHeaderBytes + k.payload_bytes) throw changed();
  std::vector<std::uint8_t> bytes;
  source_->read(k.offset, kChunkHeaderBytes + k.payload_bytes, bytes);
  const std::span<const std::uint8_t> all(bytes);
  const auto payload = all.subspan(kChunkHeaderBytes);
  if (detail::le32(all, 20) != k.crc || crc32(payload, crc32(all.first(kChunkHeaderBytes - 4))) != k.crc) throw changed();
  ++decodes_;
  try {
    auto contents = detail::decode_chunk(payload, k.records, {k.after_frame, k.serial_before});
    if (contents.frames.size() != k.frames) throw changed();
    return std::move(contents.frames);
  } catch (const DecodeError&) {
    throw changed();
  }
}

}  // namespace fdm::record
