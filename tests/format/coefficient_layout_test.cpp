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
  const std::vector<int32_t> n = {0, 2, std::numeric_limits<int32_t>::min()};
  const std::vector<int32_t> t = {1, 300, 5};
  const std::vector<int32_t> b = {-1, -70000, 6};
  const int32_t* in[3] = {n.data(), t.data(), b.data()};
  std::vector<uint8_t> bytes;
  pack_coefficients(in, 3, &bytes);
  // Normal components first: 0, 2, min -> varints 00 | 04 | ff ff ff ff 0f.
  REQUIRE(bytes.size() >= 7);
  CHECK(bytes[0] == 0x00);
  CHECK(bytes[1] == 0x04);
  CHECK(bytes[2] == 0xFF);
  CHECK(bytes[6] == 0x0F);
  CHECK(bytes.size() <= max_packed_size(3));
  std::vector<int32_t> bn(3), bt(3), bb(3);
  int32_t* out[3] = {bn.data(), bt.data(), bb.data()};
  REQUIRE(unpack_coefficients(bytes.data(), bytes.size(), 3, out));
  CHECK(bn == n);
  CHECK(bt == t);
  CHECK(bb == b);
  for (size_t k = 0; k < bytes.size(); ++k) {
    CHECK_FALSE(unpack_coefficients(bytes.data(), k, 3, out));
  }
  auto longer = bytes;
  longer.push_back(0);
  CHECK_FALSE(unpack_coefficients(longer.data(), longer.size(), 3, out));
  const std::vector<uint8_t> redundant = {0x80, 0x00, 0, 0, 0, 0, 0, 0, 0};
  CHECK_FALSE(unpack_coefficients(redundant.data(), redundant.size(), 3, out));
  const std::vector<uint8_t> oversized = {0xFF, 0xFF, 0xFF, 0xFF, 0x1F, 0, 0};
  CHECK_FALSE(unpack_coefficients(oversized.data(), oversized.size(), 1, out));
}

TEST_CASE("coefficient layout round trips random data", "[layout]") {
  std::mt19937 rng(3);
  std::vector<int32_t> c[3], back[3];
  for (auto& comp : c) {
    comp.resize(1000);
    for (auto& v : comp) v = static_cast<int32_t>(rng()) >> (rng() % 32);
  }
  const int32_t* in[3] = {c[0].data(), c[1].data(), c[2].data()};
  std::vector<uint8_t> bytes;
  pack_coefficients(in, 1000, &bytes);
  for (auto& comp : back) comp.resize(1000);
  int32_t* out[3] = {back[0].data(), back[1].data(), back[2].data()};
  REQUIRE(unpack_coefficients(bytes.data(), bytes.size(), 1000, out));
  for (int k = 0; k < 3; ++k) CHECK(back[k] == c[k]);
}
