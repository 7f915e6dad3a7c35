#include "format/chunks.h"

#include <catch2/catch.hpp>
#include <limits>

using namespace semiwave::format;

namespace {

StreamHeader sample_header() {
  StreamHeader h;
  h.transform = kTransformButterfly;
  h.levels = 2;
  h.base_vertex_count = 12;
  h.base_face_count = 20;
  h.bbox_min = {-1, -2, -3};
  h.bbox_max = {1, 2, 3.5};
  h.steps = {{0.01, 0.02}, {0.005, 0.01}};
  h.update = kUpdateEdgeEighth;
  return h;
}

}  // namespace

TEST_CASE("stream header round trip and size", "[chunks]") {
  const StreamHeader h = sample_header();
  const auto bytes = serialize_header(h);
  REQUIRE(bytes.size() == kHeaderFixedSize + 2 * kHeaderStepBytesPerLevel);
  StreamHeader back;
  std::string why;
  REQUIRE(parse_header(bytes.data(), bytes.size(), &back, &why) == FormatStatus::kOk);
  CHECK(back.transform == h.transform);
  CHECK(back.levels == 2);
  CHECK(back.base_vertex_count == 12);
  CHECK(back.base_face_count == 20);
  CHECK(back.bbox_max[2] == 3.5);
  CHECK(back.steps == h.steps);
  CHECK(back.update == kUpdateEdgeEighth);
}

TEST_CASE("stream header: the Loop vertex update goes with the Loop transform only", "[chunks]") {
  StreamHeader h = sample_header();
  h.update = kUpdateLoopVertex;
  StreamHeader out;
  std::string why;
  for (uint8_t t :
       {kTransformLinear, kTransformLoop, kTransformButterfly, kTransformButterflyNormal,
        kTransformLoopCrease, kTransformButterflyNormalCrease, uint8_t{6}}) {
    h.transform = t;
    const auto b = serialize_header(h);
    const FormatStatus s = parse_header(b.data(), b.size(), &out, &why);
    INFO("transform " << int{t} << ": " << why);
    if (t == kTransformLoop) {
      REQUIRE(s == FormatStatus::kOk);
      CHECK(out.update == kUpdateLoopVertex);
      CHECK(out.transform == t);
    } else if (t == 6) {
      CHECK(s == FormatStatus::kUnsupportedFeature);  // an unknown transform stays unknown
    } else {
      CHECK(s == FormatStatus::kMalformed);
      if (t != kTransformButterflyNormal && t != kTransformButterflyNormalCrease) {
        CHECK(why.find("Loop") != std::string::npos);
      }
    }
  }
}

TEST_CASE("stream header: the crease transforms 4 and 5 take no update", "[chunks]") {
  StreamHeader h = sample_header();
  StreamHeader out;
  std::string why;
  auto parse = [&](uint8_t transform, uint8_t update) {
    h.transform = transform;
    h.update = update;
    const auto b = serialize_header(h);
    return parse_header(b.data(), b.size(), &out, &why);
  };
  for (uint8_t t : {kTransformLoopCrease, kTransformButterflyNormalCrease}) {
    INFO("transform " << int{t});
    REQUIRE(parse(t, kUpdateNone) == FormatStatus::kOk);
    CHECK(out.transform == t);
    CHECK(out.update == kUpdateNone);
    for (uint8_t u : {kUpdateEdgeEighth, kUpdateLoopVertex}) {
      CHECK(parse(t, u) == FormatStatus::kMalformed);
      CHECK(why.find("crease transform takes no update") != std::string::npos);
    }
    CHECK(parse(t, 3) == FormatStatus::kUnsupportedFeature);  // unknown update stays unknown
  }
  CHECK(parse(6, kUpdateNone) == FormatStatus::kUnsupportedFeature);
  CHECK(why.find("unknown wavelet transform 6") != std::string::npos);
}

TEST_CASE("stream header rejects reserved bits, unknown enums, bad lengths and values",
          "[chunks]") {
  const auto good = serialize_header(sample_header());
  StreamHeader out;
  std::string why;
  auto with = [&](size_t offset, uint8_t value) {
    auto b = good;
    b[offset] = value;
    return parse_header(b.data(), b.size(), &out, &why);
  };
  CHECK(with(0, 1) == FormatStatus::kMalformed);           // flags
  CHECK(with(3, 0x80) == FormatStatus::kMalformed);        // flags, top byte
  CHECK(with(4, 6) == FormatStatus::kUnsupportedFeature);  // transform
  CHECK(with(4, 5) == FormatStatus::kMalformed);           // butterfly-normal-crease with an update
  CHECK(with(4, 4) == FormatStatus::kMalformed);           // Loop-crease with an update
  CHECK(with(4, 3) == FormatStatus::kMalformed);           // butterfly-normal with an update
  CHECK(with(6, kCodingPerPartLayout) == FormatStatus::kOk);  // coefficient coding 1
  CHECK(out.coefficient_coding == kCodingPerPartLayout);
  CHECK(with(6, 2) == FormatStatus::kUnsupportedFeature);  // coefficient coding
  CHECK(why.find("coefficient coding 2") != std::string::npos);
  CHECK(with(6, 0xff) == FormatStatus::kUnsupportedFeature);
  CHECK(with(7, 2) == FormatStatus::kMalformed);           // Loop vertex update with butterfly
  CHECK(with(7, 3) == FormatStatus::kUnsupportedFeature);  // lifting update
  CHECK(with(7, 0xff) == FormatStatus::kUnsupportedFeature);
  CHECK(with(5, 3) == FormatStatus::kMalformed);  // levels vs length
  CHECK(with(5, kMaxLevels + 1) == FormatStatus::kMalformed);
  CHECK(with(8, 2) == FormatStatus::kMalformed);  // 2 base vertices
  for (size_t n = 0; n < good.size(); ++n) {
    CHECK(parse_header(good.data(), n, &out, &why) == FormatStatus::kMalformed);
  }
  StreamHeader h = sample_header();
  h.steps[1][1] = 0.0;
  auto b = serialize_header(h);
  CHECK(parse_header(b.data(), b.size(), &out, &why) == FormatStatus::kMalformed);
  h = sample_header();
  h.bbox_min[0] = std::numeric_limits<double>::quiet_NaN();
  b = serialize_header(h);
  CHECK(parse_header(b.data(), b.size(), &out, &why) == FormatStatus::kMalformed);
  CHECK_FALSE(why.empty());
}

TEST_CASE("level chunk header round trip and checks", "[chunks]") {
  LevelChunkHeader h;
  h.level = 3;
  h.part = 1;
  h.part_count = 4;
  h.first_vertex = 100;
  h.vertex_count = 77;
  ByteWriter w;
  write_level_chunk_header(w, h);
  REQUIRE(w.size() == kLevelChunkHeaderSize);
  LevelChunkHeader back;
  std::string why;
  REQUIRE(parse_level_chunk_header(w.bytes().data(), w.size(), &back, &why) == FormatStatus::kOk);
  CHECK(back.level == 3);
  CHECK(back.part == 1);
  CHECK(back.part_count == 4);
  CHECK(back.first_vertex == 100);
  CHECK(back.vertex_count == 77);
  auto b = w.bytes();
  b[1] = 1;  // unknown split kind
  CHECK(parse_level_chunk_header(b.data(), b.size(), &back, &why) ==
        FormatStatus::kUnsupportedFeature);
  b = w.bytes();
  b[2] = 4;  // part == part_count
  CHECK(parse_level_chunk_header(b.data(), b.size(), &back, &why) == FormatStatus::kMalformed);
  b = w.bytes();
  b[6] = 1;
  CHECK(parse_level_chunk_header(b.data(), b.size(), &back, &why) == FormatStatus::kMalformed);
  CHECK(parse_level_chunk_header(b.data(), 15, &back, &why) == FormatStatus::kMalformed);
}
