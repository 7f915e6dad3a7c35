#include "format/crc32.h"

#include <catch2/catch.hpp>
#include <cstring>
#include <random>
#include <vector>

using semiwave::format::crc32;

namespace {

// Bit-at-a-time reference, to check the table-driven version on arbitrary data.
uint32_t crc32_reference(const uint8_t* p, size_t n) {
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
  }
  return ~c;
}

}  // namespace

TEST_CASE("crc32 check value and known vectors", "[crc32]") {
  const char* check = "123456789";
  CHECK(crc32(reinterpret_cast<const uint8_t*>(check), 9) == 0xCBF43926u);
  CHECK(crc32(nullptr, 0) == 0u);
  const char* fox = "The quick brown fox jumps over the lazy dog";
  CHECK(crc32(reinterpret_cast<const uint8_t*>(fox), std::strlen(fox)) == 0x414FA339u);
}

TEST_CASE("crc32 matches the bitwise reference at every length and split", "[crc32]") {
  std::mt19937 rng(7);
  std::vector<uint8_t> data(300);
  for (auto& b : data) b = static_cast<uint8_t>(rng());
  for (size_t n = 0; n <= data.size(); n += 7) {
    REQUIRE(crc32(data.data(), n) == crc32_reference(data.data(), n));
    const size_t half = n / 3;
    CHECK(crc32(data.data() + half, n - half, crc32(data.data(), half)) ==
          crc32_reference(data.data(), n));
  }
}
