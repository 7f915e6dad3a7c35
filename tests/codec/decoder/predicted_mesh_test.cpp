// swv_decoder_predicted_mesh: any level 0..J from whatever prefix has arrived, the missing
// coefficients taken as zero.
#include <catch2/catch.hpp>
#include <vector>

#include "codec/common/semi_regular.h"
#include "codec/common/wavelet.h"
#include "tests/codec/decoder/decoder_test_util.h"

using namespace semiwave;
using namespace semiwave::test;

namespace {

// A decoder fed the shortest prefix of `stream` with `ready` levels ready.
void feed_until_ready(Decoder* d, const std::vector<uint8_t>& stream, int ready) {
  for (size_t n = 0; n < stream.size() && d->levels_ready() < ready; ++n) {
    REQUIRE(d->feed(stream.data() + n, 1) == SWV_OK);
  }
  REQUIRE(d->levels_ready() == ready);
}

std::vector<Vec3> to_vec3(const std::vector<double>& xyz) {
  std::vector<Vec3> out(xyz.size() / 3);
  for (size_t v = 0; v < out.size(); ++v) out[v] = {xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]};
  return out;
}

}  // namespace

TEST_CASE("a predicted level is the synthesis of the ready level with zero coefficients",
          "[decoder][predicted]") {
  for (const char* name :
       {"ico_loop_j3", "ico_loop_vertex_j3", "ico_layouts_j3", "ico_butterfly_normal_crease_j3"}) {
    INFO(name);
    const std::vector<uint8_t> stream = golden_stream(name);
    Decoder d;
    feed_until_ready(&d, stream, 2);  // base and level 1
    swv_header_info info;
    REQUIRE(swv_decoder_header_info(d.get(), &info) == SWV_OK);
    REQUIRE(info.levels == 3);

    std::vector<double> level1, predicted;
    std::vector<uint32_t> indices1, indices;
    REQUIRE(d.mesh(1, &level1, &indices1) == SWV_OK);
    REQUIRE(d.predicted_mesh(3, &predicted, &indices) == SWV_OK);

    // The same computation from the public pieces: the hierarchy of the base, then levels 2
    // and 3 synthesized with zero details.
    std::vector<double> base_xyz;
    std::vector<uint32_t> base_indices;
    REQUIRE(d.mesh(0, &base_xyz, &base_indices) == SWV_OK);
    std::vector<Triangle> base_triangles(base_indices.size() / 3);
    for (size_t f = 0; f < base_triangles.size(); ++f) {
      base_triangles[f] = {base_indices[3 * f], base_indices[3 * f + 1], base_indices[3 * f + 2]};
    }
    auto h =
        SemiRegularHierarchy::build(static_cast<uint32_t>(base_xyz.size() / 3), base_triangles, 3);
    REQUIRE(h.is_ok());
    const auto transform = static_cast<WaveletTransform>(info.transform);
    const auto update = static_cast<WaveletUpdate>(info.update);
    std::vector<Vec3> current = to_vec3(level1), next;
    for (int j = 2; j <= 3; ++j) {
      auto stencil = build_level_stencil(transform, h.value(), j, update);
      REQUIRE(stencil.is_ok());
      const std::vector<Vec3> zeros(stencil.value().new_count());
      REQUIRE(synthesize_level(stencil.value(), update, current, zeros, &next).is_ok());
      current.swap(next);
    }
    REQUIRE(predicted.size() == 3 * current.size());
    CHECK(to_vec3(predicted) == current);
    const auto& t3 = h.value().triangles(3);
    REQUIRE(indices.size() == 3 * t3.size());
    for (size_t f = 0; f < t3.size(); ++f) {
      CHECK(indices[3 * f] == t3[f][0]);
      CHECK(indices[3 * f + 2] == t3[f][2]);
    }
    // Without an update step the level-1 vertices keep their positions.
    if (update == WaveletUpdate::kNone) {
      CHECK(std::vector<double>(predicted.begin(), predicted.begin() + level1.size()) == level1);
    }
    // A ready level is returned as decoded.
    std::vector<double> again;
    REQUIRE(d.predicted_mesh(1, &again, &indices) == SWV_OK);
    CHECK(again == level1);
  }
}

TEST_CASE("predicted levels: a complete stream predicts exactly its decoded levels",
          "[decoder][predicted]") {
  const std::vector<uint8_t> stream = golden_stream("ico_loop_j3");
  Decoder d;
  REQUIRE(d.feed(stream) == SWV_OK);
  REQUIRE(d.finish() == SWV_OK);
  for (int level = 0; level <= 3; ++level) {
    std::vector<double> a, b;
    std::vector<uint32_t> ia, ib;
    REQUIRE(d.mesh(level, &a, &ia) == SWV_OK);
    REQUIRE(d.predicted_mesh(level, &b, &ib) == SWV_OK);
    CHECK(a == b);
    CHECK(ia == ib);
  }
}

TEST_CASE("predicted levels: not before the base mesh, not beyond J, buffers checked",
          "[decoder][predicted]") {
  const std::vector<uint8_t> stream = golden_stream("ico_loop_j3");
  Decoder d;
  std::vector<double> xyz;
  std::vector<uint32_t> idx;
  CHECK(d.predicted_mesh(0, &xyz, &idx) == SWV_ERROR_LEVEL_NOT_READY);
  feed_until_ready(&d, stream, 1);  // the base mesh only
  CHECK(d.predicted_mesh(4, &xyz, &idx) == SWV_ERROR_LEVEL_NOT_READY);
  CHECK(d.predicted_mesh(-1, &xyz, &idx) == SWV_ERROR_LEVEL_NOT_READY);
  REQUIRE(d.predicted_mesh(3, &xyz, &idx) == SWV_OK);
  CHECK(xyz.size() == 3 * 642);
  CHECK(idx.size() == 3 * 1280);

  size_t vertices = 0, triangles = 0;
  std::vector<float> small(3 * 641);
  CHECK(swv_decoder_predicted_mesh(d.get(), 3, small.data(), 641, nullptr, 0, &vertices,
                                   &triangles) == SWV_ERROR_BUFFER_TOO_SMALL);
  CHECK(vertices == 642);
  CHECK(triangles == 1280);
  CHECK(swv_decoder_predicted_mesh(nullptr, 3, nullptr, 0, nullptr, 0, &vertices, &triangles) ==
        SWV_ERROR_INVALID_ARGUMENT);
}
