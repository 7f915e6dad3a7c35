// Shared by test_stream (which writes the golden streams and their manifest) and
// test_decoder (which decodes them): a 64-bit FNV-1a over a decoded level, positions as
// IEEE-754 binary64 little-endian bytes then triangle indices as uint32 little-endian.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace semiwave::test {

inline uint64_t fnv1a(const void* data, size_t size, uint64_t h = 0xcbf29ce484222325ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < size; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}

inline uint64_t level_hash(const std::vector<double>& xyz, const std::vector<uint32_t>& indices) {
  uint64_t h = fnv1a(xyz.data(), xyz.size() * sizeof(double));
  return fnv1a(indices.data(), indices.size() * sizeof(uint32_t), h);
}

// Golden files live next to this header.
inline std::string golden_dir(const std::string& source_dir) {
  return source_dir + "/tests/codec/decoder/golden/";
}

}  // namespace semiwave::test
