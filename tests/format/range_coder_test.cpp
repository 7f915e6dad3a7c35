#include "format/range_coder.h"

#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "format/bitplane_coding.h"

using namespace semiwave::format;

TEST_CASE("range coder: round trip of skewed and even bits, exact byte count", "[range_coder]") {
  std::mt19937 random(7);
  for (double p : {0.0, 0.001, 0.1, 0.5, 0.9, 1.0}) {
    for (int n : {0, 1, 2, 17, 1000, 20000}) {
      std::vector<int> bits(n);
      for (int& b : bits) b = std::uniform_real_distribution<double>(0, 1)(random) < p;
      RangeEncoder e;
      BitModel m[3];
      for (int i = 0; i < n; ++i) e.encode(m[i % 3], bits[i]);
      const std::vector<uint8_t> coded = e.finish();
      RangeDecoder d(coded.data(), coded.size());
      BitModel k[3];
      int wrong = 0;
      for (int i = 0; i < n; ++i) wrong += d.decode(k[i % 3]) != bits[i];
      INFO("p " << p << " n " << n);
      CHECK(wrong == 0);
      CHECK(d.consumed() == coded.size());
      if (p == 0.0 && n == 20000) CHECK(coded.size() < 40);  // adaptive: near 0 bits per bit
    }
  }
}

TEST_CASE("range coder: a model adapts by 1/2, 1/4, ... 1/64 as it sees symbols (spec 5.1)",
          "[range_coder]") {
  RangeEncoder e;
  BitModel m;
  // p0 after each 0: shifts 1, 1, 2, 2, 2, 2, 3.
  const uint16_t expected[] = {49152, 57344, 59392, 60928, 62080, 62944, 63268};
  for (uint16_t p : expected) {
    e.encode(m, 0);
    CHECK(m.p0 == p);
  }
  // Past 62 symbols the rate is 1/64: one 1 then takes p0 down by p0 >> 6.
  for (int i = 7; i < 62; ++i) e.encode(m, 0);
  CHECK(m.seen == kBitModelSeenCap);
  const uint16_t before = m.p0;
  e.encode(m, 1);
  CHECK(m.p0 == before - (before >> 6));
  // Long runs of either symbol keep both intervals non-empty: p0 stays in [1, 65535].
  BitModel low, high;
  for (int i = 0; i < 100000; ++i) e.encode(low, 1), e.encode(high, 0);
  CHECK(low.p0 >= 1);
  CHECK(high.p0 <= 65535);
  CHECK(high.p0 > 65000);
  CHECK(low.p0 < 500);
}

TEST_CASE("range coder: any bytes decode safely, reads past the end are counted", "[range_coder]") {
  const std::vector<uint8_t> junk = {0xFF, 0xFF, 0xFF};
  RangeDecoder d(junk.data(), junk.size());
  BitModel m;
  for (int i = 0; i < 1000; ++i) d.decode(m);
  CHECK(d.consumed() > junk.size());
}

TEST_CASE("bit planes: decoding plane by plane rebuilds the integers", "[bitplane]") {
  std::mt19937 random(3);
  const uint32_t n = 500;
  std::vector<int32_t> q[3], a[3], b[3];
  for (int c = 0; c < 3; ++c) {
    q[c].resize(n);
    for (int32_t& v : q[c]) {
      const int scale = c == 0 ? 200 : 20;
      v = static_cast<int32_t>(std::geometric_distribution<int>(0.9)(random) % scale);
      if (random() & 1) v = -v;
    }
    a[c].assign(n, 0);
    b[c].assign(n, 0);
  }
  q[0][7] = (1 << 30) - 1;  // the largest magnitude the format allows
  const VertexRange ranges[2] = {{0, 120}, {120, n}};
  const int32_t* const qs[3] = {q[0].data(), q[1].data(), q[2].data()};
  int32_t* const as[3] = {a[0].data(), a[1].data(), a[2].data()};
  int32_t* const bs[3] = {b[0].data(), b[1].data(), b[2].data()};
  for (int k = kMaxPlane; k >= 0; --k) {
    RangeEncoder e;
    PlaneContexts em, dm;
    encode_plane(e, em, qs, as, ranges, 2, k);
    const std::vector<uint8_t> coded = e.finish();
    RangeDecoder d(coded.data(), coded.size());
    decode_plane(d, dm, bs, ranges, 2, k);
    CHECK(d.consumed() == coded.size());
    for (int c = 0; c < 3; ++c) {
      REQUIRE(b[c] == a[c]);  // both sides hold the same state after every plane
      for (uint32_t o = 0; o < n; ++o) {
        const uint32_t m = static_cast<uint32_t>(q[c][o] < 0 ? -q[c][o] : q[c][o]);
        const int32_t expect = static_cast<int32_t>(m & ~((1u << k) - 1u));
        REQUIRE(a[c][o] == (q[c][o] < 0 ? -expect : expect));
      }
    }
  }
}

TEST_CASE("bit planes: a continuation carries the models into the next coded string (spec 4.2)",
          "[bitplane]") {
  std::mt19937 random(11);
  const uint32_t n = 3000;
  std::vector<int32_t> q[3], fresh[3], carried[3], decoded[3];
  for (int c = 0; c < 3; ++c) {
    q[c].resize(n);
    for (int32_t& v : q[c]) {
      v = static_cast<int32_t>(std::geometric_distribution<int>(0.2)(random) % 64);
      if (random() & 1) v = -v;
    }
    for (auto* s : {&fresh[c], &carried[c], &decoded[c]}) {
      s->resize(n);
      for (uint32_t o = 0; o < n; ++o) {  // the planes above 2 received
        const int32_t m = (q[c][o] < 0 ? -q[c][o] : q[c][o]) & ~7;
        (*s)[o] = q[c][o] < 0 ? -m : m;
      }
    }
  }
  const int32_t* const qs[3] = {q[0].data(), q[1].data(), q[2].data()};
  int32_t* const fs[3] = {fresh[0].data(), fresh[1].data(), fresh[2].data()};
  int32_t* const cs[3] = {carried[0].data(), carried[1].data(), carried[2].data()};
  int32_t* const ds[3] = {decoded[0].data(), decoded[1].data(), decoded[2].data()};
  // Plane 2 in two parts, each its own coded string (two chunks): the second part once with
  // fresh models, once continuing the first part's.
  const VertexRange first = {0, n / 2}, second = {n / 2, n};
  PlaneContexts models;
  RangeEncoder e1;
  encode_plane(e1, models, qs, cs, &first, 1, 2);
  const std::vector<uint8_t> part1 = e1.finish();
  RangeEncoder e2;
  encode_plane(e2, models, qs, cs, &second, 1, 2);
  const std::vector<uint8_t> part2 = e2.finish();
  PlaneContexts own;
  RangeEncoder e3;
  encode_plane(e3, own, qs, fs, &second, 1, 2);
  const std::vector<uint8_t> part2_fresh = e3.finish();
  // The decoder carries its models the same way and gets the same integers.
  PlaneContexts dm;
  RangeDecoder d1(part1.data(), part1.size());
  decode_plane(d1, dm, ds, &first, 1, 2);
  CHECK(d1.consumed() == part1.size());
  RangeDecoder d2(part2.data(), part2.size());
  decode_plane(d2, dm, ds, &second, 1, 2);
  CHECK(d2.consumed() == part2.size());
  for (int c = 0; c < 3; ++c) {
    REQUIRE(decoded[c] == carried[c]);
    for (uint32_t o = n / 2; o < n; ++o) REQUIRE(fresh[c][o] == carried[c][o]);
  }
  // The learned models pay off: the second part is smaller than with fresh ones.
  CHECK(part2.size() < part2_fresh.size());
}
