#include "chunk_decoder.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "codec.h"
#include "fdm/file_error.h"

namespace fdm::record::detail {
namespace {

class ChunkDecoder {
 public:
  explicit ChunkDecoder(ChunkContext ctx) : have_frame_(ctx.have_frame), last_serial_(ctx.last_serial) {}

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
    f.component_count = static_cast<std::uint8_t>(s.component_count);
    std::copy_n(s.components.begin(), s.component_count, f.components.begin());
    out_.frames.push_back(f);
    in_chunk_ = have_frame_ = true;
    serial_ = last_serial_ = f.serial;
    step_ = f.step;
    controls_ = f.inputs;
  }

  ChunkContents out_;
  bool in_chunk_ = false, have_frame_ = false;
  std::uint64_t serial_ = 0, step_ = 0, last_serial_ = 0;
  Controls controls_;
};

class SpanSource : public ByteSource {
 public:
  explicit SpanSource(std::span<const std::uint8_t> b) : b_(b) {}
  std::uint64_t size() const override { return b_.size(); }
  void read(std::uint64_t at, std::size_t n, std::vector<std::uint8_t>& out) const override {
    const auto from = b_.subspan(static_cast<std::size_t>(at), n);
    out.assign(from.begin(), from.end());
  }

 protected:
  std::span<const std::uint8_t> b_;
};

class OwnedSource : public SpanSource {
 public:
  explicit OwnedSource(std::vector<std::uint8_t> bytes) : SpanSource({}), bytes_(std::move(bytes)) { b_ = bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

// pread, so that any thread may read at any offset without a shared file position.
class FileSource : public ByteSource {
 public:
  explicit FileSource(const std::filesystem::path& file) : file_(file), fd_(::open(file.c_str(), O_RDONLY | O_CLOEXEC)) {
    struct stat st {};
    if (fd_ < 0 || ::fstat(fd_, &st) != 0) fail();
    if (S_ISDIR(st.st_mode)) {
      errno = EISDIR;
      fail();
    }
    size_ = static_cast<std::uint64_t>(st.st_size);
  }
  ~FileSource() override {
    if (fd_ >= 0) ::close(fd_);
  }
  FileSource(const FileSource&) = delete;
  FileSource& operator=(const FileSource&) = delete;

  std::uint64_t size() const override { return size_; }
  void read(std::uint64_t at, std::size_t n, std::vector<std::uint8_t>& out) const override {
    out.resize(n);
    for (std::size_t done = 0; done < n;) {
      const ssize_t got = ::pread(fd_, out.data() + done, n - done, static_cast<off_t>(at + done));
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) throw FileError(file_, 0, "", "a readable recording", got < 0 ? std::strerror(errno) : "a file shorter than when it was opened");
      done += static_cast<std::size_t>(got);
    }
  }

 private:
  [[noreturn]] void fail() const {
    const int e = errno;
    if (fd_ >= 0) ::close(fd_);
    throw FileError(file_, 0, "", "a readable recording", std::strerror(e));
  }
  std::filesystem::path file_;
  int fd_;
  std::uint64_t size_ = 0;
};

}  // namespace

ChunkContents decode_chunk(std::span<const std::uint8_t> payload, std::uint32_t count, ChunkContext ctx) {
  return ChunkDecoder(ctx).decode(payload, count);
}

std::unique_ptr<ByteSource> file_source(const std::filesystem::path& file) { return std::make_unique<FileSource>(file); }
std::unique_ptr<ByteSource> span_source(std::span<const std::uint8_t> bytes) { return std::make_unique<SpanSource>(bytes); }
std::unique_ptr<ByteSource> owned_source(std::vector<std::uint8_t> bytes) { return std::make_unique<OwnedSource>(std::move(bytes)); }

std::string hex(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

std::uint32_t le32(std::span<const std::uint8_t> b, std::size_t at) {
  ByteReader r(b.subspan(at, 4));
  return r.u32();
}

}  // namespace fdm::record::detail
