#include "fdm/record/bytes.h"

#include <algorithm>
#include <cmath>

namespace fdm::record {

void ByteWriter::str(std::string_view s) {
  const std::size_t n = std::min<std::size_t>(s.size(), 0xFFFF);
  u16(static_cast<std::uint16_t>(n));
  out_.insert(out_.end(), s.begin(), s.begin() + static_cast<std::ptrdiff_t>(n));
}

std::uint64_t ByteReader::le(int n) {
  if (remaining() < static_cast<std::size_t>(n))
    throw DecodeError("a " + std::to_string(8 * n) + "-bit field", "the end of the data");
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= std::uint64_t{in_[pos_ + static_cast<std::size_t>(i)]} << (8 * i);
  pos_ += static_cast<std::size_t>(n);
  return v;
}

double ByteReader::finite_f64(const char* what) {
  const double v = f64();
  if (!std::isfinite(v)) throw DecodeError(std::string("a finite ") + what, std::to_string(v));
  return v;
}

std::string ByteReader::str() {
  const std::size_t n = u16();
  if (remaining() < n) throw DecodeError("a string of " + std::to_string(n) + " bytes", "the end of the data");
  std::string s(reinterpret_cast<const char*>(in_.data() + pos_), n);
  pos_ += n;
  return s;
}

std::uint8_t ByteReader::below(std::uint8_t count, const char* what) {
  const std::uint8_t v = u8();
  if (v >= count) throw DecodeError(std::string("a ") + what + " code below " + std::to_string(count), std::to_string(v));
  return v;
}

}  // namespace fdm::record
