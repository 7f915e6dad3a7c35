// The full pipeline on the real dev meshes at a low J (CI time): every level of the stream
// decodes bit for bit to the encoder's closed-loop prediction, and level 0 is the
// Draco-decoded base mesh.
#include <catch2/catch.hpp>

#include "codec/decoder/semiwave_decoder.hpp"
#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/stream/encode_mesh.h"
#include "tests/support/test_data.h"

using namespace semiwave;

TEST_CASE("dev meshes: decoded levels equal the closed loop's prediction", "[stream][dev]") {
  for (const char* name : {"bunny00.off", "fandisk.off", "knot1.off", "mushroom.off", "cow.off",
                           "elephant.off", "camel.off", "bones.off", "ChineseDragon-10kv.off"}) {
    INFO(name);
    auto mesh = read_mesh(test::real_mesh(name));
    REQUIRE(mesh.is_ok());
    stream::EncodeMeshOptions options;
    options.stream.levels = 2;
    auto encoded = stream::encode_mesh(mesh.value(), options);
    REQUIRE(encoded.is_ok());
    const stream::MeshEncoding& e = encoded.value();
    Decoder d;
    REQUIRE(d.feed(e.stream.bytes) == SWV_OK);
    REQUIRE(d.finish() == SWV_OK);
    REQUIRE(d.levels_ready() == 3);
    for (int k = 0; k < 3; ++k) {
      std::vector<double> xyz;
      std::vector<uint32_t> idx;
      REQUIRE(d.mesh(k, &xyz, &idx) == SWV_OK);
      const auto& expect = e.stream.reconstruction[k];
      REQUIRE(xyz.size() == 3 * expect.size());
      size_t mismatches = 0;
      for (size_t v = 0; v < expect.size(); ++v) {
        mismatches += xyz[3 * v] != expect[v].x || xyz[3 * v + 1] != expect[v].y ||
                      xyz[3 * v + 2] != expect[v].z;
      }
      CHECK(mismatches == 0);
      if (k == 0) {
        REQUIRE(idx.size() == 3 * e.decoded_base.triangles.size());
        for (size_t v = 0; v < e.decoded_base.positions.size(); ++v) {
          CHECK(xyz[3 * v] == e.decoded_base.positions[v].x);
        }
      }
    }
  }
}

TEST_CASE("dev meshes: the finest base precision still matches the domain's base",
          "[stream][dev]") {
  // Past ~20 bits Draco's float output, not its grid, bounds the decoded base's offset; the
  // encoder's match allows for it (it used to fail with an internal error at 24 bits).
  auto mesh = read_mesh(test::real_mesh("cow.off"));
  REQUIRE(mesh.is_ok());
  stream::EncodeMeshOptions options;
  options.stream.levels = 1;
  options.base_coder.quantization_bits = stream::kMaxBaseQuantizationBits;
  auto encoded = stream::encode_mesh(mesh.value(), options);
  REQUIRE(encoded.is_ok());
  CHECK(encoded.value().base_bits == stream::kMaxBaseQuantizationBits);
}
