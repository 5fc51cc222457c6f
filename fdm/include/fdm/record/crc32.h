#pragma once
// CRC-32 (ISO-HDLC: polynomial 0x04C11DB7 reflected, initial value and final xor 0xFFFFFFFF), the
// checksum of zlib, PNG and Ethernet: "123456789" gives 0xCBF43926.
#include <cstddef>
#include <cstdint>
#include <span>

namespace fdm::record {

/// Continues a CRC over more bytes: crc32(b, crc32(a)) == crc32(a then b). Start with 0.
std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);

}  // namespace fdm::record
