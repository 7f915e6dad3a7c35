#include "format/layered_chunks.h"

#include <catch2/catch.hpp>

using namespace semiwave::format;

TEST_CASE("2.0 header: round trip and every field checked", "[layered]") {
  LayeredHeader h;
  h.transform = 3;
  h.levels = 5;
  h.base_vertex_count = 127;
  h.base_face_count = 250;
  h.step_normal = 0.001;
  h.step_tangent = 0.002;
  h.bbox_min = {-1, -2, -3};
  h.bbox_max = {1, 2, 3};
  const std::vector<uint8_t> bytes = serialize_layered_header(h);
  REQUIRE(bytes.size() == kLayeredHeaderSize);
  LayeredHeader back;
  std::string why;
  REQUIRE(parse_layered_header(bytes.data(), bytes.size(), &back, &why) == FormatStatus::kOk);
  CHECK(back.levels == 5);
  CHECK(back.step_tangent == 0.002);
  CHECK(back.bbox_max[2] == 3.0f);
  CHECK(parse_layered_header(bytes.data(), bytes.size() - 1, &back, &why) ==
        FormatStatus::kMalformed);
  auto bad = bytes;
  bad[0] = 6;  // unknown transform: a feature, not corruption
  CHECK(parse_layered_header(bad.data(), bad.size(), &back, &why) ==
        FormatStatus::kUnsupportedFeature);
  bad = bytes;
  bad[2] = 1;  // butterfly-normal takes no update
  CHECK(parse_layered_header(bad.data(), bad.size(), &back, &why) == FormatStatus::kMalformed);
  bad = bytes;
  bad[3] = 1;  // reserved
  CHECK(parse_layered_header(bad.data(), bad.size(), &back, &why) == FormatStatus::kMalformed);
  bad = bytes;
  bad[1] = 13;  // levels
  CHECK(parse_layered_header(bad.data(), bad.size(), &back, &why) == FormatStatus::kMalformed);
  bad = bytes;
  bad[19] = 0xFF;  // step_normal NaN
  bad[18] = 0xFF;
  CHECK(parse_layered_header(bad.data(), bad.size(), &back, &why) == FormatStatus::kMalformed);
  // step_base: 0 (no base units) or finite and positive.
  CHECK(back.step_base == 0.0);
  h.step_base = 0.25;
  auto with_base = serialize_layered_header(h);
  REQUIRE(parse_layered_header(with_base.data(), with_base.size(), &back, &why) ==
          FormatStatus::kOk);
  CHECK(back.step_base == 0.25);
  with_base[59] = 0xBF;  // -0.25 (sign bit)
  CHECK(parse_layered_header(with_base.data(), with_base.size(), &back, &why) ==
        FormatStatus::kMalformed);
  with_base[59] = 0x7F;  // the exponent all ones: infinite or NaN
  with_base[58] = 0xF8;
  CHECK(parse_layered_header(with_base.data(), with_base.size(), &back, &why) ==
        FormatStatus::kMalformed);
}

TEST_CASE("layer chunk header: base units (level 0) cover every face, with a base step only",
          "[layered]") {
  std::vector<LayerUnit> back;
  size_t size = 0;
  std::string why;
  ByteWriter whole;
  write_layer_chunk_header(whole, {{0, 3, 0, 250}, {2, 1, 0, 10}});
  CHECK(parse_layer_chunk_header(whole.bytes().data(), whole.size(), 3, 250, &back, &size, &why,
                                 true) == FormatStatus::kOk);
  CHECK(parse_layer_chunk_header(whole.bytes().data(), whole.size(), 3, 250, &back, &size, &why) ==
        FormatStatus::kMalformed);
  CHECK(why.find("base step is 0") != std::string::npos);
  ByteWriter part;
  write_layer_chunk_header(part, {{0, 3, 0, 249}});
  CHECK(parse_layer_chunk_header(part.bytes().data(), part.size(), 3, 250, &back, &size, &why,
                                 true) == FormatStatus::kMalformed);
  CHECK(why.find("not all 250") != std::string::npos);
}

TEST_CASE("layer chunk header: units round trip, ranges and planes checked", "[layered]") {
  const std::vector<LayerUnit> units = {{1, 9, 0, 250}, {3, 0, 200, 50}, {2, 29, 130, 1}};
  ByteWriter w;
  write_layer_chunk_header(w, units);
  const size_t header = w.size();
  w.u8(0xAB);  // coded bytes follow
  std::vector<LayerUnit> back;
  size_t size = 0;
  std::string why;
  REQUIRE(parse_layer_chunk_header(w.bytes().data(), w.size(), 3, 250, &back, &size, &why) ==
          FormatStatus::kOk);
  CHECK(size == header);
  REQUIRE(back.size() == 3);
  CHECK(back[1].first_face == 200);
  CHECK(back[1].face_count == 50);
  CHECK(back[2].plane == 29);
  // Level beyond J, faces beyond F0, truncated unit list, no units.
  CHECK(parse_layer_chunk_header(w.bytes().data(), w.size(), 2, 250, &back, &size, &why) ==
        FormatStatus::kMalformed);
  CHECK(parse_layer_chunk_header(w.bytes().data(), w.size(), 3, 249, &back, &size, &why) ==
        FormatStatus::kMalformed);
  CHECK(parse_layer_chunk_header(w.bytes().data(), 5, 3, 250, &back, &size, &why) ==
        FormatStatus::kMalformed);
  const uint8_t none = 0;
  CHECK(parse_layer_chunk_header(&none, 1, 3, 250, &back, &size, &why) == FormatStatus::kMalformed);
  ByteWriter plane;
  write_layer_chunk_header(plane, {{1, 30, 0, 1}});
  CHECK(parse_layer_chunk_header(plane.bytes().data(), plane.size(), 3, 250, &back, &size, &why) ==
        FormatStatus::kMalformed);
}

TEST_CASE("layer chunk header: the continuation flag is bit 7 of the plane byte, bits 5-6 reserved",
          "[layered]") {
  LayerUnit continued{2, 7, 40, 10};
  continued.continues = true;
  ByteWriter w;
  write_layer_chunk_header(w, {{2, 7, 0, 40}, continued});
  CHECK(w.bytes()[2] == 7);
  CHECK(w.bytes()[6] == (0x80 | 7));
  std::vector<LayerUnit> back;
  size_t size = 0;
  std::string why;
  REQUIRE(parse_layer_chunk_header(w.bytes().data(), w.size(), 3, 50, &back, &size, &why) ==
          FormatStatus::kOk);
  REQUIRE(back.size() == 2);
  CHECK_FALSE(back[0].continues);
  CHECK(back[1].continues);
  CHECK(back[1].plane == 7);
  CHECK(continues_unit(back[0], back[1]));
  CHECK_FALSE(continues_unit(back[1], back[0]));
  for (uint8_t reserved : {0x20, 0x40}) {
    std::vector<uint8_t> bad = w.bytes();
    bad[6] |= reserved;
    CHECK(parse_layer_chunk_header(bad.data(), bad.size(), 3, 50, &back, &size, &why) ==
          FormatStatus::kMalformed);
    CHECK(why.find("reserved") != std::string::npos);
  }
}
