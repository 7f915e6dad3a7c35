// The pinned golden streams of format 1.0 decode bit for bit to the pinned levels, from
// any prefix, in any piece sizes; corrupt, truncated or foreign bytes give clean errors.
#include <catch2/catch.hpp>
#include <random>

#include "format/container.h"
#include "tests/codec/decoder/decoder_test_util.h"

using namespace semiwave;
using namespace semiwave::test;

namespace {

const char* const kGoldens[] = {"ico_loop_j3", "ico_butterfly_update_split_j2",
                                "ico_loop_vertex_j3", "ico_layouts_j3",
                                "ico_butterfly_normal_crease_j3"};

// Levels complete after `n` bytes: 0 until the BASE chunk is in, then one more per level
// whose last chunk is in. Derived from the chunk framing alone.
std::vector<int> levels_after_each_prefix(const std::vector<uint8_t>& s) {
  std::vector<int> ready(s.size() + 1, 0);
  size_t pos = format::kPreambleSize;
  int levels = 0;
  std::vector<std::pair<size_t, int>> events;  // (end offset, levels ready from there)
  while (pos < s.size()) {
    format::ChunkView c;
    REQUIRE(format::parse_chunk(s.data() + pos, s.size() - pos, 1u << 30, &c) ==
            format::FormatStatus::kOk);
    pos += c.total_size;
    if (c.type == format::kChunkBaseMesh) levels = 1;
    if (c.type == format::kChunkLevel) {
      const uint16_t part = format::load_u32(c.payload) >> 16;
      const uint16_t count = format::load_u32(c.payload + 4) & 0xFFFFu;
      if (part + 1 == count) ++levels;
    }
    events.emplace_back(pos, levels);
  }
  int current = 0;
  size_t e = 0;
  for (size_t n = 0; n <= s.size(); ++n) {
    while (e < events.size() && events[e].first <= n) current = events[e++].second;
    ready[n] = current;
  }
  return ready;
}

}  // namespace

TEST_CASE("golden streams decode to the pinned levels", "[golden]") {
  for (const char* name : kGoldens) {
    INFO(name);
    const auto bytes = golden_stream(name);
    const auto pinned = golden_digests(name);
    Decoder d;
    REQUIRE(d.feed(bytes) == SWV_OK);
    REQUIRE(d.finish() == SWV_OK);
    CHECK(d.complete());
    REQUIRE(d.levels_ready() == static_cast<int>(pinned.size()));
    REQUIRE(d.level_count() == static_cast<int>(pinned.size()));
    for (int k = 0; k < d.levels_ready(); ++k) CHECK(digest(d, k) == pinned[k]);
  }
}

TEST_CASE("every prefix decodes to the right levels or reports truncation", "[golden][prefix]") {
  for (const char* name : kGoldens) {
    INFO(name);
    const auto bytes = golden_stream(name);
    const auto pinned = golden_digests(name);
    const auto expected = levels_after_each_prefix(bytes);
    // One decoder fed byte by byte passes through every prefix's state.
    Decoder incremental;
    CHECK(incremental.levels_ready() == 0);
    for (size_t n = 1; n <= bytes.size(); ++n) {
      REQUIRE(incremental.feed(&bytes[n - 1], 1) == SWV_OK);
      REQUIRE(incremental.levels_ready() == expected[n]);
    }
    for (int k = 0; k < incremental.levels_ready(); ++k) CHECK(digest(incremental, k) == pinned[k]);
    // A fresh decoder per prefix, closed with finish().
    for (size_t n = 0; n <= bytes.size(); ++n) {
      Decoder d;
      REQUIRE(d.feed(bytes.data(), n) == SWV_OK);
      REQUIRE(d.levels_ready() == expected[n]);
      const swv_status end = d.finish();
      if (n == bytes.size()) {
        REQUIRE(end == SWV_OK);
      } else {
        REQUIRE(end == SWV_ERROR_TRUNCATED);
        REQUIRE(d.error_message().find("truncated") != std::string::npos);
      }
      if (expected[n] > 0) {
        const int finest = expected[n] - 1;
        REQUIRE(digest(d, finest) == pinned[finest]);
      }
    }
  }
}

TEST_CASE("every single-byte change is detected or harmless", "[golden][corrupt]") {
  std::vector<std::string> names(std::begin(kGoldens), std::end(kGoldens));
  names.push_back("ico_layers_j3");   // format 2.0 (layered_golden_test.cpp)
  names.push_back("ico_regions_j3");  // format 2.0 with a region index (region_stream_test.cpp)
  for (const std::string& name : names) {
    INFO(name);
    const bool layered = name == "ico_layers_j3" || name == "ico_regions_j3";
    const auto bytes = golden_stream(name);
    const auto pinned = golden_digests(name);
    size_t harmless = 0;
    for (size_t i = 0; i < bytes.size(); ++i) {
      for (uint8_t flip : {uint8_t{0x01}, uint8_t{0x80}, uint8_t{0xFF}}) {
        auto c = bytes;
        c[i] ^= flip;
        Decoder d;
        swv_status s = d.feed(c);
        if (s == SWV_OK) s = d.finish();
        INFO("byte " << i << " ^ " << int(flip) << ": " << d.error_message());
        if (s == SWV_OK) {
          // Harmless: the minor version byte (newer minors stay readable).
          ++harmless;
          CHECK(i == 5);
          REQUIRE(d.levels_ready() == static_cast<int>(pinned.size()));
          for (int k = 0; k < d.levels_ready(); ++k) CHECK(digest(d, k) == pinned[k]);
          continue;
        }
        CHECK(d.levels_ready() < static_cast<int>(pinned.size()) + 1);
        if (i == 4) CHECK(s == SWV_ERROR_UNSUPPORTED_VERSION);  // never 1 <-> 2 by one flip
        if (i >= format::kPreambleSize) {
          // Inside a chunk: named in the message; checksum or an oversized length.
          CHECK(d.error_message().find("chunk #") != std::string::npos);
          CHECK((s == SWV_ERROR_CHECKSUM || s == SWV_ERROR_LIMIT_EXCEEDED ||
                 s == SWV_ERROR_TRUNCATED));
        }
        // Levels completed before the corrupt chunk stay readable and exact (in 2.0 they
        // are at the precision of the chunks before it: layered_golden_test.cpp).
        for (int k = 0; !layered && k < d.levels_ready(); ++k) CHECK(digest(d, k) == pinned[k]);
      }
    }
    CHECK(harmless == 3);
  }
}

TEST_CASE("a corrupt level chunk names the chunk and keeps the coarser levels", "[golden]") {
  const auto bytes = golden_stream("ico_loop_j3");
  // Find the LEVL chunk of level 2.
  size_t pos = format::kPreambleSize, target = 0;
  int levl = 0;
  while (pos < bytes.size()) {
    format::ChunkView c;
    REQUIRE(format::parse_chunk(bytes.data() + pos, bytes.size() - pos, 1u << 30, &c) ==
            format::FormatStatus::kOk);
    if (c.type == format::kChunkLevel && ++levl == 2) target = pos;
    pos += c.total_size;
  }
  REQUIRE(target > 0);
  auto c = bytes;
  c[target + 20] ^= 0x10;
  Decoder d;
  CHECK(d.feed(c) == SWV_ERROR_CHECKSUM);
  CHECK(d.error() == SWV_ERROR_CHECKSUM);
  CHECK(d.levels_ready() == 2);
  CHECK(d.error_message() == "chunk #3 'LEVL' (level 2) at byte " + std::to_string(target) +
                                 ": checksum mismatch (corrupt)");
  // Sticky: more bytes change nothing.
  CHECK(d.feed(bytes) == SWV_ERROR_CHECKSUM);
  CHECK(d.levels_ready() == 2);
  CHECK(digest(d, 1) == golden_digests("ico_loop_j3")[1]);
}

TEST_CASE("unknown major version, trailing garbage and foreign bytes are their own errors",
          "[golden]") {
  const auto bytes = golden_stream("ico_loop_j3");
  {
    auto c = bytes;
    c[4] = 3;
    Decoder d;
    CHECK(d.feed(c) == SWV_ERROR_UNSUPPORTED_VERSION);
    CHECK(d.error_message().find("major version 3") != std::string::npos);
  }
  {
    auto c = bytes;
    c.push_back(0);
    Decoder d;
    CHECK(d.feed(c) == SWV_ERROR_TRAILING_DATA);
    CHECK(d.levels_ready() == 4);  // the whole stream before the garbage is usable
    Decoder e;
    REQUIRE(e.feed(bytes) == SWV_OK);
    CHECK(e.feed(bytes.data(), 3) == SWV_ERROR_TRAILING_DATA);
  }
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<uint8_t> noise(8 + rng() % 4000);
    for (auto& b : noise) b = static_cast<uint8_t>(rng());
    if (trial % 2) std::copy(bytes.begin(), bytes.begin() + 8, noise.begin());  // valid preamble
    Decoder d;
    swv_status s = d.feed(noise);
    if (s == SWV_OK) s = d.finish();
    CHECK(s != SWV_OK);
    CHECK(d.levels_ready() == 0);
    if (trial % 2 == 0 && noise[0] != 'S') {
      CHECK(s == SWV_ERROR_NOT_A_STREAM);
      CHECK(d.error_message().find("not a Semiwave stream") != std::string::npos);
    }
  }
  const std::string text = "solid ascii STL or an OFF file\n";
  Decoder d;
  CHECK(d.feed(reinterpret_cast<const uint8_t*>(text.data()), text.size()) ==
        SWV_ERROR_NOT_A_STREAM);
}
