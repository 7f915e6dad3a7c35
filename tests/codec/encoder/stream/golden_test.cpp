// The golden streams of format 1.0 (tests/codec/decoder/golden/*.swv) are re-encoded here
// and must come out byte for byte identical; the manifest pins a hash of every level the
// encoder predicts, which test_decoder checks the decoder against.
// To regenerate after a deliberate format change: SEMIWAVE_UPDATE_GOLDEN=1 test_stream.
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "codec/decoder/semiwave_decoder.hpp"
#include "codec/encoder/stream/procedural.h"
#include "codec/encoder/wavelet/quantize.h"
#include "format/chunks.h"
#include "format/container.h"
#include "tests/codec/decoder/golden/golden_hash.h"
#include "tests/support/test_data.h"

using namespace semiwave;
using namespace semiwave::stream;

namespace {

struct Golden {
  const char* name;
  StreamOptions options;
  int coarse_base_bits = 0;  // format 2.0's base units (procedural_stream_input)
};

std::vector<Golden> goldens() {
  std::vector<Golden> g;
  StreamOptions loop;
  loop.levels = 3;
  loop.transform = WaveletTransform::kLoop;
  loop.writer.coefficient_coding = format::kCodingZigzagVarintPlanarZstd;  // pinned as coding 0
  g.push_back({"ico_loop_j3", loop});
  StreamOptions butterfly;
  butterfly.levels = 2;
  butterfly.transform = WaveletTransform::kButterfly;
  butterfly.update = WaveletUpdate::kEdgeEighth;
  butterfly.quantization.step = 1.0 / 512;
  butterfly.writer.coefficient_coding = format::kCodingZigzagVarintPlanarZstd;
  butterfly.writer.max_vertices_per_chunk = 64;  // level 2 in parts
  g.push_back({"ico_butterfly_update_split_j2", butterfly});
  StreamOptions loop_vertex = loop;  // Loop + Loop's vertex rule (update 2)
  loop_vertex.update = WaveletUpdate::kLoopVertex;
  g.push_back({"ico_loop_vertex_j3", loop_vertex});
  // Coding 1 (per-part layout) with the encoder's default transform and quantization, split
  // so that both layouts occur: dense parts stay planar, sparse ones take zero runs.
  StreamOptions per_part;
  per_part.levels = 3;
  per_part.quantization = wavelet::recommended_quantization(1.0 / 256);
  per_part.writer.coefficient_coding = format::kCodingPerPartLayout;
  per_part.writer.max_vertices_per_chunk = 160;
  g.push_back({"ico_layouts_j3", per_part});
  // Transform 5 (butterfly-normal with crease rules): 10 of the 30 base edges of the displaced
  // icosahedron bend by more than 45 degrees, so level 1 predicts them by the midpoint.
  StreamOptions crease;
  crease.levels = 3;
  crease.transform = WaveletTransform::kButterflyNormalCrease;
  crease.quantization = wavelet::recommended_quantization(1.0 / 1024);
  crease.writer.coefficient_coding = format::kCodingZigzagVarintPlanarZstd;
  g.push_back({"ico_butterfly_normal_crease_j3", crease});
  // Format 2.0: bit-plane layers of the default transform, every unit split in two groups of
  // base faces (so units with face ranges occur), on the 80-face base, coded with 8 bits and
  // refined to 14 by base units (spec/FORMAT-2.md 3.3).
  StreamOptions layers;
  layers.levels = 3;
  layers.quantization = wavelet::recommended_quantization(1.0 / 1024);
  layers.writer.format_major = format::kLayeredMajorVersion;
  layers.writer.layered.regions = 2;
  g.push_back({"ico_layers_j3", layers, 8});
  // A region stream: four groups of 20 base faces, each LAYR chunk one group's, and the
  // region index after BASE (spec/FORMAT-2.md 4.3).
  StreamOptions regions = layers;
  regions.writer.layered.regions = 4;
  regions.writer.layered.region_index = true;
  g.push_back({"ico_regions_j3", regions});
  return g;
}

std::string source_dir() {
  const char* s = std::getenv("SEMIWAVE_SOURCE_DIR");
  REQUIRE(s != nullptr);
  return s;
}

}  // namespace

TEST_CASE("golden streams re-encode byte for byte", "[stream][golden]") {
  const std::string dir = test::golden_dir(source_dir());
  const bool update = std::getenv("SEMIWAVE_UPDATE_GOLDEN") != nullptr;
  std::ostringstream manifest;
  manifest << "# name level vertices triangles fnv1a64 (written by test_stream)\n";
  std::ostringstream points_manifest;  // 2.0: the finest level at each refinement point
  points_manifest << "# name@point 0 vertices triangles fnv1a64 of the predicted finest level "
                     "(written by test_stream)\n";
  for (const Golden& g : goldens()) {
    const bool layered = g.options.writer.format_major == format::kLayeredMajorVersion;
    auto input = procedural_stream_input(g.options, layered ? 1 : 0, {}, g.coarse_base_bits);
    REQUIRE(input.is_ok());
    auto e = encode_stream(input.value());
    REQUIRE(e.is_ok());
    const std::vector<uint8_t>& bytes = e.value().bytes;
    if (!layered && g.options.writer.coefficient_coding == format::kCodingPerPartLayout) {
      const size_t per_part = g.options.writer.max_vertices_per_chunk;
      size_t zero_run_parts = 0, parts = 0;
      for (size_t j = 1; j < e.value().stats.level_zero_run_parts.size(); ++j) {
        zero_run_parts += e.value().stats.level_zero_run_parts[j];
        parts += (e.value().levels[j].size() + per_part - 1) / per_part;
      }
      CHECK(zero_run_parts > 0);  // the golden pins both layouts
      CHECK(zero_run_parts < parts);
    }
    const std::string path = dir + g.name + ".swv";
    if (update) {
      test::write_file(path, std::string(bytes.begin(), bytes.end()));
    }
    const std::string pinned = test::read_file(path);
    INFO(g.name);
    CHECK(pinned.size() == bytes.size());
    CHECK(pinned == std::string(bytes.begin(), bytes.end()));
    const auto& rec = e.value().reconstruction;
    for (size_t k = 0; k < rec.size(); ++k) {
      std::vector<double> xyz;
      for (const Vec3& p : rec[k]) xyz.insert(xyz.end(), {p.x, p.y, p.z});
      auto hierarchy = SemiRegularHierarchy::build(
          static_cast<uint32_t>(input.value().base.decoded.positions.size()),
          input.value().base.decoded.triangles, g.options.levels);
      REQUIRE(hierarchy.is_ok());
      std::vector<uint32_t> idx;
      for (const Triangle& t : hierarchy.value().triangles(static_cast<int>(k))) {
        idx.insert(idx.end(), t.begin(), t.end());
      }
      char line[160];
      std::snprintf(line, sizeof line, "%s %zu %zu %zu %016llx\n", g.name, k, rec[k].size(),
                    idx.size() / 3, static_cast<unsigned long long>(test::level_hash(xyz, idx)));
      manifest << line;
    }
    // 2.0: the finest level the decoder shows at each refinement point, as "<name>@<point>".
    const auto& points = e.value().stats.refinement_points;
    for (size_t i = 0; layered && i < points.size(); ++i) {
      Decoder d;
      REQUIRE(d.feed(bytes.data(), points[i]) == SWV_OK);
      std::vector<double> xyz;
      std::vector<uint32_t> idx;
      REQUIRE(d.predicted_mesh(g.options.levels, &xyz, &idx) == SWV_OK);
      char line[160];
      std::snprintf(line, sizeof line, "%s@%zu 0 %zu %zu %016llx\n", g.name, i, xyz.size() / 3,
                    idx.size() / 3, static_cast<unsigned long long>(test::level_hash(xyz, idx)));
      points_manifest << line;
    }
  }
  const std::string manifest_path = dir + "manifest.txt";
  if (update) test::write_file(manifest_path, manifest.str());
  CHECK(test::read_file(manifest_path) == manifest.str());
  const std::string points_path = dir + "layers_points.txt";
  if (update) test::write_file(points_path, points_manifest.str());
  CHECK(test::read_file(points_path) == points_manifest.str());
}
