#include "format/region_index.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "format/byte_io.h"
#include "format/layered_chunks.h"

using namespace semiwave::format;

namespace {

RegionIndex two_groups() {
  RegionIndex index;
  index.groups = {{0, 3, {-1, -1, -1}, {0, 1, 1}}, {3, 2, {0, -1, -1}, {1, 1, 1}}};
  index.chunks = {{40, 0, 0b10}, {300, 1, 0b110}, {17, 0, 0b1000}};
  return index;
}

FormatStatus parse(const std::vector<uint8_t>& bytes, uint32_t faces, RegionIndex* out,
                   std::string* why) {
  return parse_region_index(bytes.data(), bytes.size(), faces, 3, out, why);
}

}  // namespace

TEST_CASE("region index: round trip, first faces from the counts", "[region_index]") {
  const std::vector<uint8_t> bytes = serialize_region_index(two_groups());
  // 1 + 2 x (1 + 24) + 1 + (1 + 1 + 1) + (2 + 1 + 1) + (1 + 1 + 1) bytes.
  CHECK(bytes.size() == 62);
  RegionIndex back;
  std::string why;
  REQUIRE(parse(bytes, 5, &back, &why) == FormatStatus::kOk);
  REQUIRE(back.groups.size() == 2);
  CHECK(back.groups[1].first_face == 3);
  CHECK(back.groups[1].face_count == 2);
  CHECK(back.groups[0].bbox_max[1] == 1.0f);
  REQUIRE(back.chunks.size() == 3);
  CHECK(back.chunks[1].size == 300);
  CHECK(back.chunks[1].group == 1);
  CHECK(back.chunks[1].levels == 0b110);
  CHECK(back.chunks[2].levels == 0b1000);
}

TEST_CASE("region index: every inconsistency is malformed, named", "[region_index]") {
  const std::vector<uint8_t> good = serialize_region_index(two_groups());
  RegionIndex out;
  std::string why;
  // Faces must sum to F0 exactly.
  CHECK(parse(good, 6, &out, &why) == FormatStatus::kMalformed);
  CHECK(why.find("cover 5 of 6") != std::string::npos);
  CHECK(parse(good, 4, &out, &why) == FormatStatus::kMalformed);
  // Cut anywhere, or a byte added: malformed, never read past the payload.
  for (size_t n = 0; n < good.size(); ++n) {
    CHECK(parse_region_index(good.data(), n, 5, 3, &out, &why) == FormatStatus::kMalformed);
  }
  auto longer = good;
  longer.push_back(0);
  CHECK(parse(longer, 5, &out, &why) == FormatStatus::kMalformed);
  CHECK(why.find("after the chunk list") != std::string::npos);

  RegionIndex bad = two_groups();
  bad.chunks[2].group = 2;  // no such group
  CHECK(parse(serialize_region_index(bad), 5, &out, &why) == FormatStatus::kMalformed);
  bad = two_groups();
  bad.chunks[2].size = kMinLayerChunkSize - 1;  // smaller than any LAYR chunk
  CHECK(parse(serialize_region_index(bad), 5, &out, &why) == FormatStatus::kMalformed);
  // Level sets: empty, level 0 (the base has no coefficients) or beyond J = 3.
  for (uint32_t levels : {0u, 0b1u, 0b11u, 0b10000u, 0x80000000u}) {
    bad = two_groups();
    bad.chunks[1].levels = levels;
    CHECK(parse(serialize_region_index(bad), 5, &out, &why) == FormatStatus::kMalformed);
    CHECK(why.find("chunk 1 refines levels") != std::string::npos);
  }
  bad = two_groups();
  bad.groups[0].bbox_min[2] = 2;  // inverted
  CHECK(parse(serialize_region_index(bad), 5, &out, &why) == FormatStatus::kMalformed);
  bad = two_groups();
  bad.groups[1].bbox_max[0] = std::numeric_limits<float>::infinity();
  CHECK(parse(serialize_region_index(bad), 5, &out, &why) == FormatStatus::kMalformed);
  bad = two_groups();
  bad.groups[1].face_count = 0;
  bad.groups[0].face_count = 5;
  CHECK(parse(serialize_region_index(bad), 5, &out, &why) == FormatStatus::kMalformed);
}

TEST_CASE("region index: counts are limited by the payload before anything is allocated",
          "[region_index]") {
  RegionIndex out;
  std::string why;
  // 2^32 - 1 groups (for as many faces) in 5 bytes: refused from the byte count.
  ByteWriter w;
  put_varint(w, 0xFFFFFFFFu);
  CHECK(parse(w.bytes(), 0xFFFFFFFFu, &out, &why) == FormatStatus::kMalformed);
  CHECK(why.find("groups") != std::string::npos);
  // One valid group, then 2^32 - 1 chunks in no bytes.
  ByteWriter v;
  put_varint(v, 1);
  put_varint(v, 7);
  for (int i = 0; i < 6; ++i) put_f32(v, 0.0f);
  put_varint(v, 0xFFFFFFFFu);
  CHECK(parse(v.bytes(), 7, &out, &why) == FormatStatus::kMalformed);
  CHECK(why.find("chunks in 0 bytes") != std::string::npos);
  // More groups than base faces.
  RegionIndex many = two_groups();
  CHECK(parse(serialize_region_index(many), 1, &out, &why) == FormatStatus::kMalformed);
}
