// The pinned golden stream of format 2.0 (ico_layers_j3: 80 base faces, J = 3, units in two
// face groups) decodes bit for bit to the pinned levels and refinement points, from any
// prefix, in any piece sizes (single-byte changes: golden_decode_test.cpp).
#include <catch2/catch.hpp>

#include "format/container.h"
#include "tests/codec/decoder/decoder_test_util.h"

using namespace semiwave;
using namespace semiwave::test;

namespace {

// Stream offsets after each LAYR chunk, from the framing alone.
std::vector<size_t> refinement_points(const std::vector<uint8_t>& s) {
  std::vector<size_t> points;
  size_t pos = format::kPreambleSize;
  while (pos < s.size()) {
    format::ChunkView c;
    REQUIRE(format::parse_chunk(s.data() + pos, s.size() - pos, 1u << 30, &c) ==
            format::FormatStatus::kOk);
    pos += c.total_size;
    if (c.type == format::kChunkLayer) points.push_back(pos);
  }
  return points;
}

LevelDigest predicted_digest(const Decoder& d, int level) {
  std::vector<double> xyz;
  std::vector<uint32_t> idx;
  REQUIRE(d.predicted_mesh(level, &xyz, &idx) == SWV_OK);
  return {xyz.size() / 3, idx.size() / 3, level_hash(xyz, idx)};
}

}  // namespace

TEST_CASE("2.0 golden: complete levels and every refinement point as pinned", "[golden][layered]") {
  const auto bytes = golden_stream("ico_layers_j3");
  const auto pinned = golden_digests("ico_layers_j3");
  REQUIRE(bytes[4] == 2);
  Decoder d;
  REQUIRE(d.feed(bytes) == SWV_OK);
  REQUIRE(d.finish() == SWV_OK);
  REQUIRE(d.levels_ready() == 4);
  for (int k = 0; k < 4; ++k) CHECK(digest(d, k) == pinned[k]);
  const auto points = refinement_points(bytes);
  REQUIRE(points.size() >= 8);
  // Byte by byte through every prefix; at each point the pinned finest level.
  Decoder incremental;
  size_t next = 0;
  for (size_t n = 1; n <= bytes.size(); ++n) {
    REQUIRE(incremental.feed(&bytes[n - 1], 1) == SWV_OK);
    if (next < points.size() && n == points[next]) {
      INFO("point " << next);
      CHECK(predicted_digest(incremental, 3) ==
            golden_digests("ico_layers_j3@" + std::to_string(next), "layers_points.txt")[0]);
      ++next;
    }
  }
  CHECK(next == points.size());
  // A fresh decoder per prefix: truncation is only reported by finish().
  for (size_t n = 0; n < bytes.size(); n += 7) {
    Decoder p;
    REQUIRE(p.feed(bytes.data(), n) == SWV_OK);
    CHECK(p.finish() == SWV_ERROR_TRUNCATED);
  }
}

TEST_CASE(
    "2.0 golden: the major version byte read as 1 is corruption, as 2 by a 1.x reader "
    "an unsupported version",
    "[golden][layered]") {
  auto bytes = golden_stream("ico_layers_j3");
  Decoder d;
  bytes[4] = 1;  // a 1.0 decoder's view of the 2.0 HEAD: wrong length
  CHECK(d.feed(bytes) == SWV_ERROR_MALFORMED);
  format::Preamble p;
  CHECK(format::parse_preamble(golden_stream("ico_layers_j3").data(), 8, &p, false) ==
        format::FormatStatus::kUnsupportedVersion);
}
