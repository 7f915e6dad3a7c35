#include "format/container.h"

#include <catch2/catch.hpp>
#include <vector>

using namespace semiwave::format;

TEST_CASE("preamble: magic, major version, reserved bytes", "[container]") {
  ByteWriter w;
  write_preamble(w);
  REQUIRE(w.size() == kPreambleSize);
  const std::vector<uint8_t> good = w.bytes();
  CHECK(good == std::vector<uint8_t>{0x53, 0x57, 0x56, 0x1A, 1, 0, 0, 0});
  Preamble p;
  CHECK(parse_preamble(good.data(), good.size(), &p) == FormatStatus::kOk);
  CHECK(p.major == 1);
  CHECK(p.minor == 0);
  for (size_t n = 0; n < kPreambleSize; ++n) {
    CHECK(parse_preamble(good.data(), n, &p) == FormatStatus::kNeedMoreData);
  }
  std::vector<uint8_t> bad = good;
  bad[0] = 'P';
  CHECK(parse_preamble(bad.data(), 1, &p) == FormatStatus::kNotAStream);
  bad = good;
  bad[4] = 3;
  CHECK(parse_preamble(bad.data(), 5, &p) == FormatStatus::kUnsupportedVersion);
  bad[4] = 2;  // format 2.0: accepted, except by a reader that asks for 1.x only
  CHECK(parse_preamble(bad.data(), bad.size(), &p) == FormatStatus::kOk);
  CHECK(p.major == 2);
  CHECK(parse_preamble(bad.data(), 5, &p, false) == FormatStatus::kUnsupportedVersion);
  ByteWriter layered;
  write_preamble(layered, kLayeredMajorVersion);
  CHECK(layered.bytes() == std::vector<uint8_t>{0x53, 0x57, 0x56, 0x1A, 2, 0, 0, 0});
  bad = good;
  bad[5] = 7;  // a later minor of major 1 is accepted
  CHECK(parse_preamble(bad.data(), bad.size(), &p) == FormatStatus::kOk);
  bad = good;
  bad[7] = 1;
  CHECK(parse_preamble(bad.data(), bad.size(), &p) == FormatStatus::kMalformed);
}

TEST_CASE("chunk framing: round trip, every prefix incomplete, every bit flip caught",
          "[container]") {
  const std::vector<uint8_t> payload = {1, 2, 3, 4, 5, 250};
  ByteWriter w;
  write_chunk(w, kChunkLevel, payload.data(), payload.size());
  const std::vector<uint8_t> chunk = w.bytes();
  REQUIRE(chunk.size() == payload.size() + kChunkOverhead);
  ChunkView v;
  REQUIRE(parse_chunk(chunk.data(), chunk.size(), 1000, &v) == FormatStatus::kOk);
  CHECK(v.type == kChunkLevel);
  CHECK(v.length == payload.size());
  CHECK(std::vector<uint8_t>(v.payload, v.payload + v.length) == payload);
  CHECK(chunk_type_name(v.type) == "LEVL");
  for (size_t n = 0; n < chunk.size(); ++n) {
    CHECK(parse_chunk(chunk.data(), n, 1000, &v) == FormatStatus::kNeedMoreData);
  }
  CHECK(parse_chunk(chunk.data(), chunk.size(), 5, &v) == FormatStatus::kLimitExceeded);
  for (size_t i = 0; i < chunk.size(); ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      std::vector<uint8_t> c = chunk;
      c[i] ^= static_cast<uint8_t>(1u << bit);
      const FormatStatus s = parse_chunk(c.data(), c.size(), 1000, &v);
      // A flipped length either asks for more bytes, or exceeds the limit; anything else
      // must fail the CRC.
      CHECK(s != FormatStatus::kOk);
    }
  }
}

TEST_CASE("ancillary chunk types and names", "[container]") {
  CHECK_FALSE(is_ancillary(kChunkHeader));
  CHECK_FALSE(is_ancillary(kChunkEnd));
  CHECK(is_ancillary(fourcc("meta")));
  CHECK(chunk_type_name(0x01020304u) == "0x01020304");
}
