// The decoder's implicit-connectivity synthesis at the default J = 5 on real meshes (closed,
// open, CAD, many components): every level decodes bit for bit to the encoder's closed loop
// (which runs the explicit stencils), its triangles are the hierarchy's, and two threads
// change nothing.
#include <catch2/catch.hpp>
#include <cstring>

#include "codec/common/semi_regular.h"
#include "codec/decoder/semiwave_decoder.hpp"
#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/stream/encode_mesh.h"
#include "tests/support/test_data.h"

using namespace semiwave;

TEST_CASE("dev meshes at J = 5: lattice decoding equals the closed loop",
          "[stream][dev][lattice]") {
  for (const char* name : {"bunny00.off", "mushroom.off", "bones.off", "fandisk.off"}) {
    auto mesh = read_mesh(test::real_mesh(name));
    REQUIRE(mesh.is_ok());
    stream::EncodeMeshOptions options;
    options.stream.levels = 5;
    auto encoded = stream::encode_mesh(mesh.value(), options);
    REQUIRE(encoded.is_ok());
    const stream::MeshEncoding& e = encoded.value();
    auto hierarchy = SemiRegularHierarchy::build(
        static_cast<uint32_t>(e.decoded_base.positions.size()), e.decoded_base.triangles, 5);
    REQUIRE(hierarchy.is_ok());
    for (int threads : {1, 2}) {
      INFO(name << ", " << threads << " threads");
      Decoder d;
      REQUIRE(d.set_threads(threads) == SWV_OK);
      REQUIRE(d.feed(e.stream.bytes) == SWV_OK);
      REQUIRE(d.finish() == SWV_OK);
      REQUIRE(d.levels_ready() == 6);
      for (int k = 0; k <= 5; ++k) {
        INFO("level " << k);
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
        const auto& triangles = hierarchy.value().triangles(k);
        REQUIRE(idx.size() == 3 * triangles.size());
        CHECK(std::memcmp(idx.data(), triangles.data(), idx.size() * sizeof(uint32_t)) == 0);
      }
    }
  }
}
