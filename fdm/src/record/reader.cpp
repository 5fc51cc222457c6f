#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

#include "codec.h"
#include "fdm/file_error.h"
#include "fdm/record/crc32.h"
#include "fdm/record/recording.h"

namespace fdm::record {
namespace {

std::string hex(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

std::uint32_t le32(std::span<const std::uint8_t> b, std::size_t at) {
  ByteReader r(b.subspan(at, 4));
  return r.u32();
}

// The header: preamble, payload, CRC. Any damage here is an error: without it nothing can be
// interpreted. Returns the offset of the first chunk.
std::size_t read_header(std::span<const std::uint8_t> b, const std::filesystem::path& name, RecordingHeader& h) {
  if (b.size() < kPreambleBytes || !std::equal(kMagic.begin(), kMagic.end(), b.begin()))
    throw FileError(name, 0, "", "a flightsim recording (it starts with the bytes \"FLTSREC\" 0x1a)",
                    b.size() < kMagic.size() ? std::to_string(b.size()) + " bytes" : "other bytes at offset 0");
  ByteReader pre(b.subspan(8, 8));
  const std::uint16_t version = pre.u16();
  pre.u16();  // flags: none defined
  const std::uint32_t length = pre.u32();
  if (version < kOldestVersion || version > kVersion)
    throw FileError(name, 0, "", "recording format version " + std::to_string(kOldestVersion) + " to " + std::to_string(kVersion),
                    "version " + std::to_string(version));
  if (length > kMaxHeaderBytes || b.size() - kPreambleBytes < std::size_t{length} + 4)
    throw FileError(name, 0, "", "a header of " + std::to_string(length) + " bytes and its CRC at offset 16",
                    "a file of " + std::to_string(b.size()) + " bytes");
  const std::size_t crc_at = kPreambleBytes + length;
  const std::uint32_t stored = le32(b, crc_at), actual = crc32(b.subspan(0, crc_at));
  if (stored != actual)
    throw FileError(name, 0, "", "the header CRC-32 " + hex(stored) + " at offset " + std::to_string(crc_at),
                    hex(actual) + " (the header is damaged)");
  ByteReader r(b.subspan(kPreambleBytes, length));
  try {
    h = codec::get_header(r);
    if (!r.done()) throw DecodeError("the header to end after " + std::to_string(r.position()) + " bytes", std::to_string(length) + " bytes");
  } catch (const DecodeError& e) {
    throw FileError(name, 0, "", e.expected + " in the header (offset " + std::to_string(kPreambleBytes + r.position()) + ")", e.found);
  }
  return crc_at + 4;
}

// What one chunk holds, decoded in full before anything goes into the recording, so that a
// chunk that fails half-way adds nothing.
struct ChunkContents {
  std::vector<Frame> frames;
  std::vector<double> components;
  std::vector<rt::CommandRecord> commands;
  std::vector<rt::EventRecord> events;
  std::vector<rt::FaultRecord> faults;
  std::vector<rt::MomentRecord> moments;
  std::vector<rt::StreamRecord> log;
  std::optional<EndRecord> end;
};

class ChunkDecoder {
 public:
  ChunkDecoder(const Recording& rec, std::size_t component_base) : component_base_(component_base) {
    if (!rec.frames.empty()) last_serial_ = rec.frames.back().serial;
    have_frame_ = !rec.frames.empty();
  }

  ChunkContents decode(std::span<const std::uint8_t> payload, std::uint32_t count) {
    ByteReader r(payload);
    for (std::uint32_t i = 0; i < count; ++i) record(r);
    if (!r.done()) throw DecodeError("the chunk to end after its " + std::to_string(count) + " records", std::to_string(r.remaining()) + " more bytes");
    return std::move(out_);
  }

 private:
  void record(ByteReader& r) {
    const std::uint8_t type = r.u8();
    switch (static_cast<RecordType>(type)) {
      case RecordType::Step: return step(r);
      case RecordType::Command: return ordered(codec::get_command(r), out_.commands);
      case RecordType::Event: return ordered(codec::get_event(r), out_.events);
      case RecordType::Fault: return ordered(codec::get_fault(r), out_.faults);
      case RecordType::Moment: return ordered(codec::get_moment(r), out_.moments);
      case RecordType::End:
        out_.end = EndRecord{r.u64(), r.u64()};
        return;
    }
    throw DecodeError("a record type from 1 to 6", std::to_string(type));
  }

  // Commands, events and faults come after the step they follow.
  template <class T>
  void ordered(const T& rec, std::vector<T>& into) {
    if (have_frame_ && rec.serial < last_serial_)
      throw DecodeError("a record at step " + std::to_string(last_serial_) + " or later", "step " + std::to_string(rec.serial));
    into.push_back(rec);
    out_.log.emplace_back(rec);
  }

  void step(ByteReader& r) {
    const std::uint8_t flags = r.u8();
    if (flags & ~(codec::kSerialPresent | codec::kStepPresent | codec::kControlsPresent))
      throw DecodeError("step flags below 8", std::to_string(flags));
    if (!in_chunk_ && (flags & (codec::kSerialPresent | codec::kStepPresent)) != (codec::kSerialPresent | codec::kStepPresent))
      throw DecodeError("the first step of a chunk to carry its serial and step", "flags " + std::to_string(flags));
    Frame f;
    f.serial = (flags & codec::kSerialPresent) ? r.u64() : serial_ + 1;
    f.step = (flags & codec::kStepPresent) ? r.u64() : step_ + 1;
    f.inputs = (flags & codec::kControlsPresent) ? codec::get_controls(r, controls_) : controls_;
    if (have_frame_ && f.serial <= last_serial_)
      throw DecodeError("a step serial above " + std::to_string(last_serial_), std::to_string(f.serial));
    rt::PlainState s;
    codec::get_state(r, s);
    f.pos_ecef_m = s.pos_ecef_m;
    f.att_ecef_wxyz = s.att_ecef_wxyz;
    f.vel_body_mps = s.vel_body_mps;
    f.omega_body_rps = s.omega_body_rps;
    f.components_begin = static_cast<std::uint32_t>(component_base_ + out_.components.size());
    f.component_count = static_cast<std::uint8_t>(s.component_count);
    out_.components.insert(out_.components.end(), s.components.begin(), s.components.begin() + s.component_count);
    out_.frames.push_back(f);
    in_chunk_ = have_frame_ = true;
    serial_ = last_serial_ = f.serial;
    step_ = f.step;
    controls_ = f.inputs;
  }

  std::size_t component_base_;
  ChunkContents out_;
  bool in_chunk_ = false, have_frame_ = false;
  std::uint64_t serial_ = 0, step_ = 0, last_serial_ = 0;
  Controls controls_;
};

template <class T>
void append(std::vector<T>& to, std::vector<T>& from) {
  to.insert(to.end(), std::make_move_iterator(from.begin()), std::make_move_iterator(from.end()));
}

void merge(Recording& rec, ChunkContents& c) {
  append(rec.frames, c.frames);
  append(rec.components, c.components);
  append(rec.commands, c.commands);
  append(rec.events, c.events);
  append(rec.faults, c.faults);
  append(rec.moments, c.moments);
  append(rec.log, c.log);
  if (c.end) rec.end = c.end;
}

class ChunkScanner {
 public:
  ChunkScanner(std::span<const std::uint8_t> b, const std::filesystem::path& name, Recording& rec)
      : b_(b), name_(name), rec_(rec) {}

  void run(std::size_t pos) {
    while (pos < b_.size()) pos = chunk_at(pos);
  }

 private:
  void warn(std::size_t at, const std::string& what) {
    rec_.warnings.push_back(name_.string() + ": offset " + std::to_string(at) + ": " + what);
  }

  // The next offset that holds the chunk tag, after `pos`; the file size if none.
  std::size_t resync(std::size_t pos) const {
    for (std::size_t p = pos + 1; p + 4 <= b_.size(); ++p)
      if (le32(b_, p) == kChunkTag) return p;
    return b_.size();
  }

  std::size_t skip_damaged(std::size_t pos, const std::string& what) {
    ++rec_.bad_chunks;
    const std::size_t next = resync(pos);
    warn(pos, what + "; skipped " + std::to_string(next - pos) + " bytes");
    return next;
  }

  std::size_t chunk_at(std::size_t pos) {
    const std::size_t left = b_.size() - pos;
    if (left < kChunkHeaderBytes) return truncated(pos, "inside a chunk header");
    ByteReader h(b_.subspan(pos, kChunkHeaderBytes));
    const std::uint32_t tag = h.u32(), length = h.u32();
    h.u64();  // first serial: for seeking without decoding
    const std::uint32_t count = h.u32(), stored = h.u32();
    if (tag != kChunkTag) return skip_damaged(pos, "no chunk tag (\"CHNK\")");
    if (length > kMaxChunkPayload) return skip_damaged(pos, "a chunk length of " + std::to_string(length) + " bytes (damaged)");
    if (left - kChunkHeaderBytes < length) {
      const std::size_t next = resync(pos);
      if (next < b_.size()) return skip_damaged(pos, "a chunk that overruns the next one (damaged length)");
      return truncated(pos, "inside a chunk (" + std::to_string(left - kChunkHeaderBytes) + " of its " +
                                std::to_string(length) + " bytes, or its length is damaged)");
    }
    const auto payload = b_.subspan(pos + kChunkHeaderBytes, length);
    const std::uint32_t actual = crc32(payload, crc32(b_.subspan(pos, kChunkHeaderBytes - 4)));
    if (actual != stored) return skip_damaged(pos, "bad CRC-32 in a chunk (stored " + hex(stored) + ", computed " + hex(actual) + ")");
    try {
      ChunkContents c = ChunkDecoder(rec_, rec_.components.size()).decode(payload, count);
      merge(rec_, c);
      ++rec_.chunks;
    } catch (const DecodeError& e) {
      ++rec_.bad_chunks;
      warn(pos, "a chunk that does not decode (expected " + e.expected + ", found " + e.found + "); skipped");
    }
    return pos + kChunkHeaderBytes + length;
  }

  std::size_t truncated(std::size_t pos, const std::string& where) {
    rec_.truncated = true;
    warn(pos, "the file ends " + where + ": played up to the last whole chunk");
    return b_.size();
  }

  std::span<const std::uint8_t> b_;
  const std::filesystem::path& name_;
  Recording& rec_;
};

}  // namespace

rt::PlainState Recording::state(const Frame& f) const {
  rt::PlainState s;
  s.pos_ecef_m = f.pos_ecef_m;
  s.att_ecef_wxyz = f.att_ecef_wxyz;
  s.vel_body_mps = f.vel_body_mps;
  s.omega_body_rps = f.omega_body_rps;
  s.component_count = f.component_count;
  for (std::size_t i = 0; i < f.component_count; ++i) s.components[i] = components[f.components_begin + i];
  return s;
}

double Recording::timeline_s(std::uint64_t serial) const {
  if (frames.empty()) return 0.0;
  return static_cast<double>(serial - frames.front().serial) * header.step_s;
}

double Recording::duration_s() const { return frames.empty() ? 0.0 : timeline_s(frames.back().serial); }

bool Recording::contiguous() const {
  return frames.empty() || frames.back().serial - frames.front().serial + 1 == frames.size();
}

Recording parse_recording(std::span<const std::uint8_t> bytes, const std::filesystem::path& name) {
  Recording rec;
  rec.file = name;
  rec.file_bytes = bytes.size();
  const std::size_t first_chunk = read_header(bytes, name, rec.header);
  ChunkScanner(bytes, name, rec).run(first_chunk);
  if (!rec.end && !rec.truncated)
    rec.warnings.push_back(name.string() + ": no end record: the recorder did not close the file (killed?)");
  return rec;
}

Recording read_recording(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FileError(file, 0, "", "a readable recording", std::strerror(errno));
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw FileError(file, 0, "", "a readable recording", "a read error");
  return parse_recording(bytes, file);
}

}  // namespace fdm::record
