// Streams with a lifting update, through the whole encoder: the decoded finest level stays
// within a few quantization steps of the remesh. (With the edge-eighth update the closed loop
// starts from the open-loop analysis's base, which the encoder must therefore give Draco.)
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "codec/decoder/semiwave_decoder.hpp"
#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/stream/encode_mesh.h"
#include "codec/encoder/wavelet/quantize.h"
#include "tests/support/test_data.h"

using namespace semiwave;

TEST_CASE("update streams decode to within a few steps of the remesh", "[stream][update]") {
  // Measured worst vertex error in steps (of 1/1000 of the diagonal): fandisk 4.5 and mushroom
  // 5.7 with edge-eighth (over 100 when the sites were its base), fandisk 14.5 with loop-vertex
  // (coded from the sites; its base vertices carry the contracted coarse errors, closed_loop.h).
  struct Case {
    const char* mesh;
    WaveletUpdate update;
    double max_steps;
  };
  for (const Case& c : {Case{"fandisk.off", WaveletUpdate::kEdgeEighth, 8},
                        Case{"mushroom.off", WaveletUpdate::kEdgeEighth, 8},
                        Case{"fandisk.off", WaveletUpdate::kLoopVertex, 25}}) {
    INFO(c.mesh << " update " << wavelet_update_name(c.update));
    auto mesh = read_mesh(test::real_mesh(c.mesh));
    REQUIRE(mesh.is_ok());
    stream::EncodeMeshOptions options;
    options.stream.levels = 3;
    options.stream.transform = WaveletTransform::kLoop;
    options.stream.update = c.update;
    const double step = 1.0 / 1000;
    options.stream.quantization = wavelet::recommended_quantization(step);
    auto prepared = stream::prepare_mesh(mesh.value(), options);
    REQUIRE(prepared.is_ok());
    auto encoded = stream::encode_stream(prepared.value().stream_input);
    REQUIRE(encoded.is_ok());

    Decoder d;
    REQUIRE(d.feed(encoded.value().bytes) == SWV_OK);
    REQUIRE(d.finish() == SWV_OK);
    std::vector<double> xyz;
    std::vector<uint32_t> idx;
    REQUIRE(d.mesh(3, &xyz, &idx) == SWV_OK);
    const std::vector<Vec3>& target = prepared.value().stream_input.target;
    REQUIRE(xyz.size() == 3 * target.size());
    double worst = 0;
    for (size_t v = 0; v < target.size(); ++v) {
      worst = std::max(worst, norm(Vec3{xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]} - target[v]));
    }
    const double diagonal = prepared.value().stream_input.bbox.diagonal();
    INFO("worst vertex error " << worst / (step * diagonal) << " steps");
    CHECK(worst < c.max_steps * step * diagonal);
  }
}
