#include "format/coefficient_layout.h"

#include <catch2/catch.hpp>
#include <limits>
#include <random>
#include <vector>

using namespace semiwave::format;

TEST_CASE("zigzag maps small magnitudes to small codes", "[layout]") {
  CHECK(zigzag_encode(0) == 0u);
  CHECK(zigzag_encode(-1) == 1u);
  CHECK(zigzag_encode(1) == 2u);
  CHECK(zigzag_encode(-2) == 3u);
  CHECK(zigzag_encode(std::numeric_limits<int32_t>::max()) == 0xFFFFFFFEu);
  CHECK(zigzag_encode(std::numeric_limits<int32_t>::min()) == 0xFFFFFFFFu);
  for (int32_t v : {0, 1, -1, 63, -64, 64, 1 << 20, -(1 << 30), std::numeric_limits<int32_t>::min(),
                    std::numeric_limits<int32_t>::max()}) {
    CHECK(zigzag_decode(zigzag_encode(v)) == v);
  }
}

TEST_CASE("coefficient layout: planar order, exact round trip, strict parsing", "[layout]") {
  const std::vector<int32_t> c = {0, 1, -1, 2, 300, -70000, std::numeric_limits<int32_t>::min(), 5, 6};
  std::vector<uint8_t> bytes;
  pack_coefficients(c.data(), 3, &bytes);
  // Normal components first: 0, 2, min -> varints 00 | 04 | ff ff ff ff 0f.
  REQUIRE(bytes.size() >= 7);
  CHECK(bytes[0] == 0x00);
  CHECK(bytes[1] == 0x04);
  CHECK(bytes[2] == 0xFF);
  CHECK(bytes[6] == 0x0F);
  CHECK(bytes.size() <= max_packed_size(3));
  std::vector<int32_t> back(9);
  REQUIRE(unpack_coefficients(bytes.data(), bytes.size(), 3, back.data()));
  CHECK(back == c);
  for (size_t n = 0; n < bytes.size(); ++n) {
    CHECK_FALSE(unpack_coefficients(bytes.data(), n, 3, back.data()));
  }
  auto longer = bytes;
  longer.push_back(0);
  CHECK_FALSE(unpack_coefficients(longer.data(), longer.size(), 3, back.data()));
  const std::vector<uint8_t> redundant = {0x80, 0x00, 0, 0, 0, 0, 0, 0, 0};
  CHECK_FALSE(unpack_coefficients(redundant.data(), redundant.size(), 3, back.data()));
  const std::vector<uint8_t> oversized = {0xFF, 0xFF, 0xFF, 0xFF, 0x1F};
  std::vector<int32_t> one(3);
  CHECK_FALSE(unpack_coefficients(oversized.data(), oversized.size(), 1, one.data()));
}

TEST_CASE("coefficient layout round trips random data", "[layout]") {
  std::mt19937 rng(3);
  std::vector<int32_t> c(3 * 1000);
  for (auto& v : c) v = static_cast<int32_t>(rng()) >> (rng() % 32);
  std::vector<uint8_t> bytes;
  pack_coefficients(c.data(), 1000, &bytes);
  std::vector<int32_t> back(c.size());
  REQUIRE(unpack_coefficients(bytes.data(), bytes.size(), 1000, back.data()));
  CHECK(back == c);
}
