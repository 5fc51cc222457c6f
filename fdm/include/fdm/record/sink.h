#pragma once
// Where a recording's bytes go. Abstract so that tests can inject a write error (a full disk)
// and benchmarks can write to memory; FileSink is the real one.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace fdm::record {

class Sink {
 public:
  virtual ~Sink() = default;
  /// All the bytes or false (then error() says why; the sink is unusable from then on).
  virtual bool write(std::span<const std::uint8_t> bytes) = 0;
  virtual std::string error() const = 0;
};

/// A file written with write(2): once write returns, the bytes are in the kernel and survive
/// the process being killed (SIGKILL). With `sync`, every write is followed by fdatasync, so
/// they also survive a power cut (at the cost of a disk round trip per chunk).
class FileSink final : public Sink {
 public:
  explicit FileSink(std::filesystem::path path, bool sync = false);
  ~FileSink() override;
  FileSink(const FileSink&) = delete;
  FileSink& operator=(const FileSink&) = delete;

  bool write(std::span<const std::uint8_t> bytes) override;
  std::string error() const override { return error_; }
  bool ok() const { return error_.empty(); }

 private:
  void fail(const char* what);
  std::filesystem::path path_;
  bool sync_;
  int fd_ = -1;
  std::string error_;
};

class MemorySink final : public Sink {
 public:
  bool write(std::span<const std::uint8_t> bytes) override {
    bytes_.insert(bytes_.end(), bytes.begin(), bytes.end());
    return true;
  }
  std::string error() const override { return {}; }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

}  // namespace fdm::record
