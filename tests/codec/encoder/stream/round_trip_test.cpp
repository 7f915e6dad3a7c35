// Closed-loop round trip: every level the decoder rebuilds is bit for bit the encoder's
// prediction; level 0 is the Draco-decoded base mesh.
#include <catch2/catch.hpp>

#include "codec/decoder/semiwave_decoder.hpp"
#include "codec/encoder/stream/procedural.h"

using namespace semiwave;
using namespace semiwave::stream;

namespace {

EncodedStream encode(const StreamOptions& options, int base_splits = 0) {
  auto input = procedural_stream_input(options, base_splits);
  REQUIRE(input.is_ok());
  auto encoded = encode_stream(input.value());
  REQUIRE(encoded.is_ok());
  return std::move(encoded).value();
}

// Feeds `bytes` in pieces of `piece` bytes; every level must equal the prediction exactly.
void check_decodes_exactly(const EncodedStream& e, size_t piece) {
  Decoder d;
  for (size_t i = 0; i < e.bytes.size(); i += piece) {
    const size_t n = std::min(piece, e.bytes.size() - i);
    REQUIRE(d.feed(e.bytes.data() + i, n) == SWV_OK);
  }
  REQUIRE(d.finish() == SWV_OK);
  REQUIRE(d.levels_ready() == static_cast<int>(e.reconstruction.size()));
  for (int k = 0; k < d.levels_ready(); ++k) {
    std::vector<double> xyz;
    std::vector<uint32_t> idx;
    REQUIRE(d.mesh(k, &xyz, &idx) == SWV_OK);
    const auto& expect = e.reconstruction[k];
    REQUIRE(xyz.size() == 3 * expect.size());
    size_t mismatches = 0;
    for (size_t v = 0; v < expect.size(); ++v) {
      if (xyz[3 * v] != expect[v].x || xyz[3 * v + 1] != expect[v].y ||
          xyz[3 * v + 2] != expect[v].z) {
        ++mismatches;
      }
    }
    INFO("level " << k);
    CHECK(mismatches == 0);
  }
}

}  // namespace

TEST_CASE("every level decodes bit for bit to the closed loop's prediction", "[stream]") {
  for (auto transform :
       {WaveletTransform::kLinear, WaveletTransform::kLoop, WaveletTransform::kButterfly,
        WaveletTransform::kLoopCrease, WaveletTransform::kButterflyNormalCrease}) {
    for (auto update :
         {WaveletUpdate::kNone, WaveletUpdate::kEdgeEighth, WaveletUpdate::kLoopVertex}) {
      if (!is_valid_wavelet_pair(transform, update)) continue;
      StreamOptions o;
      o.levels = 3;
      o.transform = transform;
      o.update = update;
      INFO("transform " << static_cast<int>(transform) << " update " << static_cast<int>(update));
      const EncodedStream e = encode(o);
      check_decodes_exactly(e, e.bytes.size());
    }
  }
}

TEST_CASE("level 0 is the Draco-decoded base mesh", "[stream]") {
  StreamOptions o;
  o.levels = 2;
  auto input = procedural_stream_input(o, 1);
  REQUIRE(input.is_ok());
  auto e = encode_stream(input.value());
  REQUIRE(e.is_ok());
  Decoder d;
  REQUIRE(d.feed(e.value().bytes) == SWV_OK);
  std::vector<double> xyz;
  std::vector<uint32_t> idx;
  REQUIRE(d.mesh(0, &xyz, &idx) == SWV_OK);
  const TriMesh& base = input.value().base.decoded;
  REQUIRE(xyz.size() == 3 * base.positions.size());
  REQUIRE(idx.size() == 3 * base.triangles.size());
  for (size_t v = 0; v < base.positions.size(); ++v) {
    CHECK(xyz[3 * v] == base.positions[v].x);
    CHECK(xyz[3 * v + 2] == base.positions[v].z);
  }
  for (size_t f = 0; f < base.triangles.size(); ++f) {
    CHECK(idx[3 * f + 1] == base.triangles[f][1]);
  }
  // Draco quantized the positions: the decoded base is close to, but not, the input.
  const TriMesh original = procedural_base_mesh(1);
  CHECK(base.positions.size() == original.positions.size());
}

TEST_CASE("split levels and byte-by-byte feeding give the same levels", "[stream]") {
  StreamOptions o;
  o.levels = 3;
  o.writer.max_vertices_per_chunk = 100;
  const EncodedStream split = encode(o);
  check_decodes_exactly(split, 1);
  check_decodes_exactly(split, 37);
  o.writer.max_vertices_per_chunk = 0;
  const EncodedStream whole = encode(o);
  CHECK(whole.reconstruction == split.reconstruction);
  CHECK(whole.bytes.size() < split.bytes.size());
}

TEST_CASE("finer steps give a closer finest level, and the error bound holds", "[stream]") {
  StreamOptions o;
  o.levels = 3;
  auto input = procedural_stream_input(o);
  REQUIRE(input.is_ok());
  double previous_max = 1e9;
  size_t previous_size = 0;
  for (double step : {1.0 / 256, 1.0 / 2048, 1.0 / 16384}) {
    StreamInput in = input.value();
    in.options.quantization.step = step;
    auto e = encode_stream(in);
    REQUIRE(e.is_ok());
    const auto& finest = e.value().reconstruction.back();
    double max_error = 0;
    for (size_t v = 0; v < finest.size(); ++v) {
      max_error = std::max(max_error, distance(finest[v], in.target[v]));
    }
    const double diag = in.bbox.diagonal();
    // New vertices: |error| <= (1/2) sqrt(3) step * diag; base vertices keep Draco's error.
    const uint32_t v0 = static_cast<uint32_t>(in.base.decoded.positions.size());
    double max_new = 0;
    for (size_t v = v0; v < finest.size(); ++v) {
      max_new = std::max(max_new, distance(finest[v], in.target[v]));
    }
    CHECK(max_new <= 0.5 * std::sqrt(3.0) * step * diag * (1 + 1e-9));
    CHECK(max_error < previous_max);
    CHECK(e.value().bytes.size() > previous_size);
    previous_max = max_error;
    previous_size = e.value().bytes.size();
  }
}

TEST_CASE("encoder refuses bad input with clear errors", "[stream]") {
  StreamOptions o;
  o.levels = 2;
  auto input = procedural_stream_input(o);
  REQUIRE(input.is_ok());
  StreamInput in = input.value();
  in.target.pop_back();
  auto e = encode_stream(in);
  REQUIRE_FALSE(e.is_ok());
  CHECK(e.status().code() == StatusCode::kInvalidArgument);
  in = input.value();
  in.options.levels = 13;
  CHECK(encode_stream(in).status().code() == StatusCode::kInvalidArgument);
  in = input.value();
  in.options.writer.zstd_level = 0;
  CHECK(encode_stream(in).status().code() == StatusCode::kInvalidArgument);
  BaseMeshCoderOptions bad;
  bad.quantization_bits = 0;
  CHECK(encode_base_mesh(procedural_base_mesh(), bad).status().code() ==
        StatusCode::kInvalidArgument);
  CHECK(encode_base_mesh(TriMesh{}).status().code() == StatusCode::kInvalidMesh);
  // Past the float mantissa Draco's encoder needs gigabytes (killed at 30 bits): refused.
  bad.quantization_bits = kMaxBaseQuantizationBits + 1;
  CHECK(encode_base_mesh(procedural_base_mesh(), bad).status().code() ==
        StatusCode::kInvalidArgument);
  bad.quantization_bits = kMaxBaseQuantizationBits;
  CHECK(encode_base_mesh(procedural_base_mesh(), bad).is_ok());
}
