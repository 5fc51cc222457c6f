#include <algorithm>
#include <iterator>

#include "chunk_decoder.h"
#include "codec.h"
#include "fdm/file_error.h"
#include "fdm/record/crc32.h"
#include "fdm/record/frame_store.h"
#include "fdm/record/recording.h"

namespace fdm::record {
namespace {

using detail::ByteSource;
using detail::hex;
using detail::le32;

// The header: preamble, payload, CRC. Any damage here is an error: without it nothing can be
// interpreted. Returns the offset of the first chunk.
std::size_t read_header(const ByteSource& src, const std::filesystem::path& name, RecordingHeader& h) {
  const std::uint64_t size = src.size();
  std::vector<std::uint8_t> b;
  src.read(0, static_cast<std::size_t>(std::min<std::uint64_t>(size, kPreambleBytes)), b);
  if (b.size() < kPreambleBytes || !std::equal(kMagic.begin(), kMagic.end(), b.begin()))
    throw FileError(name, 0, "", "a flightsim recording (it starts with the bytes \"FLTSREC\" 0x1a)",
                    b.size() < kMagic.size() ? std::to_string(b.size()) + " bytes" : "other bytes at offset 0");
  ByteReader pre(std::span<const std::uint8_t>(b).subspan(8, 8));
  const std::uint16_t version = pre.u16();
  pre.u16();  // flags: none defined
  const std::uint32_t length = pre.u32();
  if (version < kOldestVersion || version > kVersion)
    throw FileError(name, 0, "", "recording format version " + std::to_string(kOldestVersion) + " to " + std::to_string(kVersion),
                    "version " + std::to_string(version));
  if (length > kMaxHeaderBytes || size - kPreambleBytes < std::uint64_t{length} + 4)
    throw FileError(name, 0, "", "a header of " + std::to_string(length) + " bytes and its CRC at offset 16",
                    "a file of " + std::to_string(size) + " bytes");
  const std::size_t crc_at = kPreambleBytes + length;
  src.read(0, crc_at + 4, b);
  const std::uint32_t stored = le32(b, crc_at), actual = crc32(std::span(b).first(crc_at));
  if (stored != actual)
    throw FileError(name, 0, "", "the header CRC-32 " + hex(stored) + " at offset " + std::to_string(crc_at),
                    hex(actual) + " (the header is damaged)");
  ByteReader r(std::span<const std::uint8_t>(b).subspan(kPreambleBytes, length));
  try {
    h = codec::get_header(r);
    if (!r.done()) throw DecodeError("the header to end after " + std::to_string(r.position()) + " bytes", std::to_string(length) + " bytes");
  } catch (const DecodeError& e) {
    throw FileError(name, 0, "", e.expected + " in the header (offset " + std::to_string(kPreambleBytes + r.position()) + ")", e.found);
  }
  return crc_at + 4;
}

template <class T>
void append(std::vector<T>& to, std::vector<T>& from) {
  to.insert(to.end(), std::make_move_iterator(from.begin()), std::make_move_iterator(from.end()));
}

// A good chunk into the recording: its frames too (in memory), or only its place in the index
// (streamed: `store`).
void merge(Recording& rec, detail::ChunkContents& c, FrameStore* store, FrameStore::Chunk where) {
  if (!store) {
    append(rec.frames, c.frames);
  } else if (!c.frames.empty()) {
    where.frames = static_cast<std::uint32_t>(c.frames.size());
    where.first_frame = store->frame_count();
    where.first_serial = c.frames.front().serial;
    where.last_serial = c.frames.back().serial;
    store->add(where);
  }
  append(rec.commands, c.commands);
  append(rec.events, c.events);
  append(rec.faults, c.faults);
  append(rec.moments, c.moments);
  append(rec.log, c.log);
  if (c.end) rec.end = c.end;
}

// Every chunk after the header, in file order: checked, decoded and merged, or skipped with a
// warning that names its offset.
class ChunkScanner {
 public:
  ChunkScanner(const ByteSource& src, const std::filesystem::path& name, Recording& rec, FrameStore* store)
      : src_(src), size_(src.size()), name_(name), rec_(rec), store_(store) {}

  void run(std::uint64_t pos) {
    while (pos < size_) pos = chunk_at(pos);
  }

 private:
  void warn(std::uint64_t at, const std::string& what) {
    rec_.warnings.push_back(name_.string() + ": offset " + std::to_string(at) + ": " + what);
  }

  // The next offset that holds the chunk tag, after `pos`; the file size if none. Read in blocks
  // that overlap by three bytes, so that a tag across two blocks is found.
  std::uint64_t resync(std::uint64_t pos) {
    constexpr std::size_t kBlock = 1 << 16;
    for (std::uint64_t from = pos + 1; from + 4 <= size_; from += kBlock - 3) {
      const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(kBlock, size_ - from));
      src_.read(from, n, block_);
      for (std::size_t p = 0; p + 4 <= n; ++p)
        if (le32(block_, p) == kChunkTag) return from + p;
    }
    return size_;
  }

  std::uint64_t skip_damaged(std::uint64_t pos, const std::string& what) {
    ++rec_.bad_chunks;
    const std::uint64_t next = resync(pos);
    warn(pos, what + "; skipped " + std::to_string(next - pos) + " bytes");
    return next;
  }

  std::uint64_t chunk_at(std::uint64_t pos) {
    const std::uint64_t left = size_ - pos;
    if (left < kChunkHeaderBytes) return truncated(pos, "inside a chunk header");
    src_.read(pos, kChunkHeaderBytes, header_);
    ByteReader h(header_);
    const std::uint32_t tag = h.u32(), length = h.u32();
    h.u64();  // first serial: for seeking without decoding
    const std::uint32_t count = h.u32(), stored = h.u32();
    if (tag != kChunkTag) return skip_damaged(pos, "no chunk tag (\"CHNK\")");
    if (length > kMaxChunkPayload) return skip_damaged(pos, "a chunk length of " + std::to_string(length) + " bytes (damaged)");
    if (left - kChunkHeaderBytes < length) {
      const std::uint64_t next = resync(pos);
      if (next < size_) return skip_damaged(pos, "a chunk that overruns the next one (damaged length)");
      return truncated(pos, "inside a chunk (" + std::to_string(left - kChunkHeaderBytes) + " of its " +
                                std::to_string(length) + " bytes, or its length is damaged)");
    }
    src_.read(pos + kChunkHeaderBytes, length, payload_);
    const std::uint32_t actual = crc32(payload_, crc32(std::span(header_).first(kChunkHeaderBytes - 4)));
    if (actual != stored) return skip_damaged(pos, "bad CRC-32 in a chunk (stored " + hex(stored) + ", computed " + hex(actual) + ")");
    try {
      const detail::ChunkContext before = context_;
      detail::ChunkContents c = detail::decode_chunk(payload_, count, before);
      if (!c.frames.empty()) context_ = {true, c.frames.back().serial};
      merge(rec_, c, store_, {pos, length, count, stored, 0, 0, 0, 0, before.have_frame, before.last_serial});
      ++rec_.chunks;
    } catch (const DecodeError& e) {
      ++rec_.bad_chunks;
      warn(pos, "a chunk that does not decode (expected " + e.expected + ", found " + e.found + "); skipped");
    }
    return pos + kChunkHeaderBytes + length;
  }

  std::uint64_t truncated(std::uint64_t pos, const std::string& where) {
    rec_.truncated = true;
    warn(pos, "the file ends " + where + ": played up to the last whole chunk");
    return size_;
  }

  const ByteSource& src_;
  const std::uint64_t size_;
  const std::filesystem::path& name_;
  Recording& rec_;
  FrameStore* store_;
  detail::ChunkContext context_;  // after the last good chunk
  std::vector<std::uint8_t> header_, payload_, block_;
};

// The header, then every chunk; `store` (streamed) takes the index of the frames.
Recording scan(const ByteSource& src, const std::filesystem::path& name, FrameStore* store) {
  Recording rec;
  rec.file = name;
  rec.file_bytes = src.size();
  const std::size_t first_chunk = read_header(src, name, rec.header);
  ChunkScanner(src, name, rec, store).run(first_chunk);
  if (!rec.end && !rec.truncated)
    rec.warnings.push_back(name.string() + ": no end record: the recorder did not close the file (killed?)");
  return rec;
}

Recording streamed(std::unique_ptr<ByteSource> src, const std::filesystem::path& name) {
  const ByteSource& bytes = *src;
  auto store = std::make_shared<FrameStore>(std::move(src), name);
  Recording rec = scan(bytes, name, store.get());
  if (store->frame_count() > 0) rec.store = std::move(store);
  return rec;
}

}  // namespace

rt::PlainState Recording::state(const Frame& f) {
  rt::PlainState s;
  s.pos_ecef_m = f.pos_ecef_m;
  s.att_ecef_wxyz = f.att_ecef_wxyz;
  s.vel_body_mps = f.vel_body_mps;
  s.omega_body_rps = f.omega_body_rps;
  s.component_count = f.component_count;
  std::copy_n(f.components.begin(), f.component_count, s.components.begin());
  return s;
}

std::size_t Recording::frame_count() const { return store ? store->frame_count() : frames.size(); }

Frame Recording::frame(std::size_t i) const { return store ? store->frame(i) : frames[i]; }

std::size_t Recording::frame_at_serial(std::uint64_t serial) const {
  if (store) return store->frame_at_serial(serial);
  const auto it = std::upper_bound(frames.begin(), frames.end(), serial, [](std::uint64_t s, const Frame& f) { return s < f.serial; });
  return static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, (it - frames.begin()) - 1));
}

std::uint64_t Recording::first_serial() const { return store ? store->first_serial() : frames.front().serial; }
std::uint64_t Recording::last_serial() const { return store ? store->last_serial() : frames.back().serial; }

double Recording::timeline_s(std::uint64_t serial) const {
  if (frame_count() == 0) return 0.0;
  return static_cast<double>(serial - first_serial()) * header.step_s;
}

double Recording::duration_s() const { return frame_count() == 0 ? 0.0 : timeline_s(last_serial()); }

bool Recording::contiguous() const { return frame_count() == 0 || last_serial() - first_serial() + 1 == frame_count(); }

Recording parse_recording(std::span<const std::uint8_t> bytes, const std::filesystem::path& name) {
  return scan(*detail::span_source(bytes), name, nullptr);
}

Recording read_recording(const std::filesystem::path& file) { return scan(*detail::file_source(file), file, nullptr); }

Recording open_recording(const std::filesystem::path& file) { return streamed(detail::file_source(file), file); }

Recording index_recording(std::span<const std::uint8_t> bytes, const std::filesystem::path& name) {
  return streamed(detail::owned_source({bytes.begin(), bytes.end()}), name);
}

}  // namespace fdm::record
