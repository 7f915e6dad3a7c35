#include "format/coefficient_layout.h"

#include <catch2/catch.hpp>
#include <limits>
#include <random>
#include <vector>

#include "format/chunks.h"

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

namespace {

struct Planes {
  std::vector<int32_t> c[3];
  explicit Planes(size_t n) {
    for (auto& comp : c) comp.assign(n, 0);
  }
  size_t size() const { return c[0].size(); }
  const int32_t* const* in() {
    ptrs_in[0] = c[0].data(), ptrs_in[1] = c[1].data(), ptrs_in[2] = c[2].data();
    return ptrs_in;
  }
  int32_t* const* out() {
    ptrs_out[0] = c[0].data(), ptrs_out[1] = c[1].data(), ptrs_out[2] = c[2].data();
    return ptrs_out;
  }
  bool operator==(const Planes& o) const {
    return c[0] == o.c[0] && c[1] == o.c[1] && c[2] == o.c[2];
  }

 private:
  const int32_t* ptrs_in[3] = {};
  int32_t* ptrs_out[3] = {};
};

// n coefficients per plane, each nonzero with probability `density`, magnitudes of all sizes.
Planes random_planes(size_t n, double density, uint32_t seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution nonzero(density);
  Planes p(n);
  for (auto& comp : p.c) {
    for (auto& v : comp) {
      if (!nonzero(rng)) continue;
      do {
        v = static_cast<int32_t>(rng()) >> (rng() % 32);
      } while (v == 0);
    }
  }
  return p;
}

std::vector<uint8_t> pack(uint8_t coding, uint8_t layout, Planes& p) {
  std::vector<uint8_t> bytes;
  pack_part_content(coding, layout, p.in(), p.size(), &bytes);
  return bytes;
}

}  // namespace

TEST_CASE("zero-run layout: runs of every plane, then the nonzero values", "[layout]") {
  Planes p(4);
  p.c[0] = {0, 0, 5, 0};
  p.c[1] = {0, 0, 0, 0};
  p.c[2] = {-1, 2, 0, 3};
  // RUNS normal 2 | 1, tangent 4, bitangent 0 | 0 | 1 | 0; VALUES zigzag - 1: 9, 0, 3, 5.
  const std::vector<uint8_t> expect = {0x01, 2, 1, 4, 0, 0, 1, 0, 9, 0, 3, 5};
  CHECK(pack(kCodingPerPartLayout, kLayoutZeroRuns, p) == expect);
  Planes back(4);
  uint8_t layout = 0xEE;
  std::string why;
  REQUIRE(unpack_part_content(kCodingPerPartLayout, expect.data(), expect.size(), 4, back.out(),
                              &layout, &why));
  CHECK(layout == kLayoutZeroRuns);
  CHECK(back == p);
  // Layout 0 of coding 1 is the layout byte then exactly coding 0's content.
  std::vector<uint8_t> planar = pack(kCodingZigzagVarintPlanarZstd, kLayoutPlanar, p);
  planar.insert(planar.begin(), kLayoutPlanar);
  CHECK(pack(kCodingPerPartLayout, kLayoutPlanar, p) == planar);
  REQUIRE(unpack_part_content(kCodingPerPartLayout, planar.data(), planar.size(), 4, back.out(),
                              &layout));
  CHECK(layout == kLayoutPlanar);
  CHECK(back == p);
}

TEST_CASE("both layouts round trip at every density, within the content size bounds", "[layout]") {
  uint32_t seed = 1;
  for (size_t n :
       {size_t{1}, size_t{2}, size_t{127}, size_t{128}, size_t{129}, size_t{1000}, size_t{20000}}) {
    for (double density : {0.0, 0.01, 0.3, 1.0}) {
      INFO("n " << n << " density " << density);
      Planes p = random_planes(n, density, seed++);
      for (uint8_t coding : {kCodingZigzagVarintPlanarZstd, kCodingPerPartLayout}) {
        for (uint8_t layout : {kLayoutPlanar, kLayoutZeroRuns}) {
          if (coding == kCodingZigzagVarintPlanarZstd && layout != kLayoutPlanar) continue;
          const std::vector<uint8_t> bytes = pack(coding, layout, p);
          const ContentSizeBounds bounds = part_content_size_bounds(coding, n);
          CHECK(bytes.size() >= bounds.min);
          CHECK(bytes.size() <= bounds.max);
          Planes back(n);
          uint8_t got = 0xEE;
          std::string why;
          REQUIRE(
              unpack_part_content(coding, bytes.data(), bytes.size(), n, back.out(), &got, &why));
          CHECK(got == layout);
          CHECK(back == p);
        }
      }
    }
  }
}

TEST_CASE("coding 1 content size bounds are tight", "[layout]") {
  for (size_t n : {size_t{1}, size_t{100}, size_t{5000}}) {
    Planes p(n);  // all zero: one run per plane (n < 128: one byte each)
    if (n < 128) CHECK(pack(kCodingPerPartLayout, kLayoutZeroRuns, p).size() == 4);
    for (auto& comp : p.c) comp.assign(n, std::numeric_limits<int32_t>::min());
    // Every run 0 (n + 1 bytes per plane), every value 5 bytes: 18n + 4 in all.
    CHECK(pack(kCodingPerPartLayout, kLayoutZeroRuns, p).size() ==
          part_content_size_bounds(kCodingPerPartLayout, n).max);
  }
  CHECK(part_content_size_bounds(kCodingPerPartLayout, 10).min == 4);
  CHECK(part_content_size_bounds(kCodingZigzagVarintPlanarZstd, 10).min == 30);
  CHECK(part_content_size_bounds(kCodingZigzagVarintPlanarZstd, 10).max == 150);
  CHECK(part_content_size_bounds(2, 10).max == 0);
}

TEST_CASE("zero-run layout: every prefix, extension and byte change is refused or canonical",
          "[layout]") {
  for (double density : {0.05, 0.5}) {
    Planes p = random_planes(40, density, 7);
    p.c[0][3] = std::numeric_limits<int32_t>::min();
    p.c[2][39] = std::numeric_limits<int32_t>::max();
    const std::vector<uint8_t> good = pack(kCodingPerPartLayout, kLayoutZeroRuns, p);
    Planes back(40);
    std::string why;
    for (size_t k = 0; k < good.size(); ++k) {
      CHECK_FALSE(unpack_part_content(kCodingPerPartLayout, good.data(), k, 40, back.out()));
    }
    for (uint8_t extra : {0x00, 0x01, 0x80}) {
      auto longer = good;
      longer.push_back(extra);
      CHECK_FALSE(unpack_part_content(kCodingPerPartLayout, longer.data(), longer.size(), 40,
                                      back.out(), nullptr, &why));
    }
    // A changed byte either breaks the content or gives other coefficients whose content is
    // exactly the changed bytes: the decoder accepts only what the packer writes.
    size_t accepted = 0, refused = 0;
    for (size_t i = 0; i < good.size(); ++i) {
      for (int v = 0; v < 256; ++v) {
        if (v == good[i]) continue;
        auto bad = good;
        bad[i] = static_cast<uint8_t>(v);
        uint8_t layout = 0;
        if (unpack_part_content(kCodingPerPartLayout, bad.data(), bad.size(), 40, back.out(),
                                &layout)) {
          ++accepted;
          REQUIRE(pack(kCodingPerPartLayout, layout, back) == bad);
        } else {
          ++refused;
        }
      }
    }
    CHECK(accepted > 0);
    CHECK(refused > accepted);
  }
}

TEST_CASE("zero-run layout: specific refusals name the problem", "[layout]") {
  Planes back(3);
  std::string why;
  auto refuse = [&](std::vector<uint8_t> bytes, const char* reason) {
    INFO(reason);
    why.clear();
    CHECK_FALSE(unpack_part_content(kCodingPerPartLayout, bytes.data(), bytes.size(), 3, back.out(),
                                    nullptr, &why));
    CHECK(why.find(reason) != std::string::npos);
  };
  refuse({}, "layout byte");
  refuse({0x02, 3, 3, 3}, "unknown part layout 2");
  refuse({0xFF, 3, 3, 3}, "unknown part layout 255");
  refuse({0x01, 4, 3, 3}, "overflows");                 // 4 zeros in a plane of 3
  refuse({0x01, 2, 1, 3, 3}, "overflows");              // 2 zeros, a value, then 1 more
  refuse({0x01, 0x83, 0x00, 3, 3}, "non-canonical");    // 3 as two bytes
  refuse({0x01, 3, 3, 2, 0}, "nonzero value missing");  // RUNS ask for one value
  refuse({0x01, 3, 3, 2, 0, 0, 0}, "bytes after");      // one value too many
  refuse({0x01, 3, 3, 2, 0, 0xFF, 0xFF, 0xFF, 0xFF, 0x0F}, "outside int32");
  refuse({0x01, 3, 3, 2, 0, 0xFF, 0xFF, 0xFF, 0xFF, 0x1F}, "over 32 bits");
  refuse({0x00, 0, 0, 0, 0, 0, 0, 0, 0}, "planar layout");  // 8 varints, 9 needed
  const std::vector<uint8_t> ok = {0x01, 3, 3, 2, 0, 0xFE, 0xFF, 0xFF, 0xFF, 0x0F};
  REQUIRE(unpack_part_content(kCodingPerPartLayout, ok.data(), ok.size(), 3, back.out()));
  CHECK(back.c[2][2] == std::numeric_limits<int32_t>::min());
  CHECK_FALSE(unpack_part_content(2, ok.data(), ok.size(), 3, back.out(), nullptr, &why));
  CHECK(std::string(part_layout_name(kLayoutZeroRuns)) == "zero-runs");
  CHECK(std::string(part_layout_name(7)) == "unknown");
}
