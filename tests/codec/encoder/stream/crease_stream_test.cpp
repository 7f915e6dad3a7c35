// Streams with the crease transforms (4, 5): the decoder derives the same crease tags as the
// encoder's closed loop, so every level decodes bit for bit, on procedural and real input.
#include <algorithm>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "codec/common/wavelet.h"
#include "codec/decoder/semiwave_decoder.hpp"
#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/stream/encode_mesh.h"
#include "codec/encoder/stream/procedural.h"
#include "format/chunks.h"
#include "tests/support/test_data.h"

using namespace semiwave;

namespace {

// Crease tags level j's prediction used: from the decoder's level j-1.
size_t crease_tags(WaveletTransform t, const SemiRegularHierarchy& h, int j,
                   const std::vector<Vec3>& coarse) {
  auto stencil = build_level_stencil(t, h, j);
  REQUIRE(stencil.is_ok());
  std::vector<LocalFrame> frames;
  std::vector<uint8_t> crease;
  compute_frames(stencil.value(), coarse, &frames, &crease);
  return static_cast<size_t>(std::count(crease.begin(), crease.end(), 1));
}

void check_decodes_exactly(const std::vector<uint8_t>& bytes,
                           const std::vector<std::vector<Vec3>>& reconstruction) {
  Decoder d;
  REQUIRE(d.feed(bytes) == SWV_OK);
  REQUIRE(d.finish() == SWV_OK);
  REQUIRE(d.levels_ready() == static_cast<int>(reconstruction.size()));
  for (int k = 0; k < d.levels_ready(); ++k) {
    std::vector<double> xyz;
    std::vector<uint32_t> idx;
    REQUIRE(d.mesh(k, &xyz, &idx) == SWV_OK);
    const auto& expect = reconstruction[k];
    REQUIRE(xyz.size() == 3 * expect.size());
    size_t mismatches = 0;
    for (size_t v = 0; v < expect.size(); ++v) {
      mismatches += xyz[3 * v] != expect[v].x || xyz[3 * v + 1] != expect[v].y ||
                    xyz[3 * v + 2] != expect[v].z;
    }
    INFO("level " << k);
    CHECK(mismatches == 0);
  }
}

}  // namespace

TEST_CASE("crease streams: the header names the transform, the levels decode bit for bit",
          "[stream][crease]") {
  for (WaveletTransform t :
       {WaveletTransform::kLoopCrease, WaveletTransform::kButterflyNormalCrease}) {
    INFO(wavelet_transform_name(t));
    stream::StreamOptions o;
    o.levels = 3;
    o.transform = t;
    auto input = stream::procedural_stream_input(o);
    REQUIRE(input.is_ok());
    auto e = stream::encode_stream(input.value());
    REQUIRE(e.is_ok());
    Decoder d;
    REQUIRE(d.feed(e.value().bytes) == SWV_OK);
    swv_header_info info;
    REQUIRE(swv_decoder_header_info(d.get(), &info) == SWV_OK);
    CHECK(info.transform == static_cast<uint32_t>(t));
    check_decodes_exactly(e.value().bytes, e.value().reconstruction);
    // The tags are in use: some base edges of the displaced icosahedron are creases.
    auto h = SemiRegularHierarchy::build(
        static_cast<uint32_t>(input.value().base.decoded.positions.size()),
        input.value().base.decoded.triangles, o.levels);
    REQUIRE(h.is_ok());
    CHECK(crease_tags(t, h.value(), 1, e.value().reconstruction[0]) > 0);
  }
  stream::StreamOptions o;
  o.levels = 2;
  o.transform = WaveletTransform::kLoopCrease;
  o.update = WaveletUpdate::kLoopVertex;
  auto input = stream::procedural_stream_input(o);
  REQUIRE(input.is_ok());
  CHECK_FALSE(stream::encode_stream(input.value()).is_ok());  // no update with crease rules
}

TEST_CASE("crease streams on fandisk: tags on the CAD edges, bit-exact decode",
          "[stream][crease][dev]") {
  auto mesh = read_mesh(test::real_mesh("fandisk.off"));
  REQUIRE(mesh.is_ok());
  stream::EncodeMeshOptions options;
  options.stream.levels = 3;
  options.stream.transform = WaveletTransform::kButterflyNormalCrease;
  auto encoded = stream::encode_mesh(mesh.value(), options);
  REQUIRE(encoded.is_ok());
  const stream::MeshEncoding& e = encoded.value();
  check_decodes_exactly(e.stream.bytes, e.stream.reconstruction);
  auto h = SemiRegularHierarchy::build(static_cast<uint32_t>(e.decoded_base.positions.size()),
                                       e.decoded_base.triangles, 3);
  REQUIRE(h.is_ok());
  CHECK(crease_tags(options.stream.transform, h.value(), 3, e.stream.reconstruction[2]) > 50);
}

TEST_CASE("semiwave encode --transform loop-crease|butterfly-normal-crease: info names them",
          "[cli][crease][dev]") {
  const std::string dir = test::temp_dir();
  const std::string swv = dir + "/mushroom.swv", out = dir + "/mushroom.off";
  for (const char* name : {"loop-crease", "butterfly-normal-crease"}) {
    INFO(name);
    auto r = test::run_cli(
        {"encode", test::real_mesh("mushroom.off"), swv, "--levels", "2", "--transform", name});
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    r = test::run_cli({"info", swv, "--json"});
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["header"]["transform"] == name);
    CHECK(j["valid"] == true);
    CHECK(test::run_cli({"decode", swv, out}).exit_code == 0);
    r = test::run_cli({"encode", test::real_mesh("mushroom.off"), swv, "--levels", "2",
                       "--transform", name, "--update", "loop-vertex"});
    CHECK(r.exit_code == 2);  // refused before any work
    CHECK(r.err.find("crease transforms take none") != std::string::npos);
  }
}
