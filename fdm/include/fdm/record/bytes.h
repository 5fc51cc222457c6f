#pragma once
// Little-endian encoding of the recording format's fields, whatever the host's byte order.
// ByteReader never reads past its span: a short or malformed field throws DecodeError, which the
// reader turns into a warning (inside a chunk) or a FileError (in the header).
#include <bit>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fdm::record {

/// What a field should have been and what was there (the two halves of a FileError).
struct DecodeError : std::runtime_error {
  DecodeError(std::string expected_, std::string found_)
      : std::runtime_error("expected " + expected_ + ", found " + found_), expected(std::move(expected_)), found(std::move(found_)) {}
  std::string expected, found;
};

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void f64(double v) { le(std::bit_cast<std::uint64_t>(v), 8); }  // the exact bits: re-simulation needs them
  /// u16 length, then the bytes (longer strings are cut at 65535 bytes).
  void str(std::string_view s);

 private:
  void le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t>& out_;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> in) : in_(in) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(le(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  double f64() { return std::bit_cast<double>(le(8)); }
  /// A finite f64 (the header's numbers: a NaN there is a corrupt or hostile file).
  double finite_f64(const char* what);
  std::string str();
  /// A u8 that must be below `count` (an enumeration).
  std::uint8_t below(std::uint8_t count, const char* what);
  std::size_t position() const { return pos_; }
  std::size_t remaining() const { return in_.size() - pos_; }
  bool done() const { return pos_ == in_.size(); }

 private:
  std::uint64_t le(int n);
  std::span<const std::uint8_t> in_;
  std::size_t pos_ = 0;
};

}  // namespace fdm::record
