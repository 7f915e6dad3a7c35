// CRC-32 as in zlib, PNG and Ethernet (IEEE 802.3): reflected polynomial 0xEDB88320,
// initial value 0xFFFFFFFF, final XOR 0xFFFFFFFF. crc32("123456789") == 0xCBF43926.
// Every Semiwave chunk carries one over its type, length and payload.
#pragma once

#include <cstddef>
#include <cstdint>

namespace semiwave::format {

// CRC-32 of `size` bytes. To checksum data in pieces, pass the previous result as `crc`.
uint32_t crc32(const uint8_t* data, size_t size, uint32_t crc = 0);

}  // namespace semiwave::format
