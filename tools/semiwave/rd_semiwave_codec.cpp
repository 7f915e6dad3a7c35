#include "tools/semiwave/rd_semiwave_codec.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "codec/common/semi_regular.h"
#include "codec/decoder/semiwave_decoder.hpp"
#include "codec/encoder/base_domain/base_domain.h"
#include "codec/encoder/base_domain/surface_locator.h"
#include "codec/encoder/remesh/base_correspondence.h"
#include "codec/encoder/remesh/remesh.h"
#include "codec/encoder/stream/stream_writer.h"
#include "codec/encoder/wavelet/quantize.h"

namespace semiwave::cli {
namespace {

std::string step_name(double step) {
  char buffer[48];
  const double inverse = 1.0 / step;
  if (std::abs(inverse - std::round(inverse)) < 1e-9 * inverse) {
    std::snprintf(buffer, sizeof buffer, "step 1/%.0f", inverse);
  } else {
    std::snprintf(buffer, sizeof buffer, "step %.6g", step);
  }
  return buffer;
}

class SemiwaveCodec : public rd::RdCodec {
 public:
  explicit SemiwaveCodec(SemiwaveRdOptions options) : options_(std::move(options)) {}
  std::string name() const override { return "semiwave"; }

  Status run(const TriMesh& input, const rd::StateSink& sink) const override {
    // The stages before the quantizer do not depend on the step: run them once.
    Result<PreparedSemiwave> prepared = prepare_semiwave(input, options_);
    if (!prepared.is_ok()) return prepared.status();
    for (double step : options_.steps) {
      Result<stream::EncodedStream> encoded = encode_prepared(prepared.value(), options_, step);
      if (!encoded.is_ok()) return encoded.status();
      const Status reported = report_truncations(encoded.value(), step_name(step), sink);
      if (!reported.is_ok()) return reported;
    }
    return Status::ok();
  }

 private:
  // Feeds the stream to the decoder library one level at a time, as a viewer receives it, and
  // reports the mesh it can show after each level's last byte.
  static Status report_truncations(const stream::EncodedStream& encoded, const std::string& setting,
                                   const rd::StateSink& sink) {
    const stream::StreamStatistics& stats = encoded.stats;
    Decoder decoder;
    size_t fed = 0;
    size_t end = stats.preamble_and_header_bytes;
    double decode_seconds = 0;
    for (size_t level = 0; level < stats.level_bytes.size(); ++level) {
      end += stats.level_bytes[level];
      if (end > encoded.bytes.size()) {
        return Status(StatusCode::kInternal, "stream statistics exceed the stream's size");
      }
      const auto t0 = std::chrono::steady_clock::now();
      swv_status s = decoder.feed(encoded.bytes.data() + fed, end - fed);
      rd::DecodedState state;
      std::vector<double> xyz;
      std::vector<uint32_t> indices;
      if (s == SWV_OK) s = decoder.mesh(static_cast<int>(level), &xyz, &indices);
      decode_seconds +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (s != SWV_OK) {
        return Status(StatusCode::kInternal, "decoder on a " + std::to_string(end) +
                                                 "-byte prefix, level " + std::to_string(level) +
                                                 ": " + decoder.error_message());
      }
      fed = end;
      state.setting = setting;
      state.level = static_cast<int>(level);
      state.bytes = end;
      state.decode_seconds = decode_seconds;
      state.mesh.positions.resize(xyz.size() / 3);
      for (size_t v = 0; v < state.mesh.positions.size(); ++v) {
        state.mesh.positions[v] = {xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]};
      }
      state.mesh.triangles.resize(indices.size() / 3);
      for (size_t f = 0; f < state.mesh.triangles.size(); ++f) {
        state.mesh.triangles[f] = {indices[3 * f], indices[3 * f + 1], indices[3 * f + 2]};
      }
      sink(std::move(state));
    }
    return Status::ok();
  }

  SemiwaveRdOptions options_;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Result<PreparedSemiwave> prepare_semiwave(const TriMesh& input, const SemiwaveRdOptions& o) {
  // The same stages, in the same order, as stream::encode_mesh (`semiwave encode`).
  PreparedSemiwave out;
  auto t0 = std::chrono::steady_clock::now();
  BaseDomainOptions domain_options;
  domain_options.target_base_faces = o.base_faces;
  domain_options.weights = o.weights;
  Result<BaseDomain> domain = build_base_domain(input, domain_options);
  if (!domain.is_ok()) return domain.status();
  const BaseDomain& d = domain.value();
  out.seconds.base_domain = seconds_since(t0);
  out.seconds.tiling = d.seconds.tiling;
  out.seconds.straightening = d.seconds.straightening;
  out.seconds.parameterization = d.seconds.parameterization;

  t0 = std::chrono::steady_clock::now();
  Result<stream::CodedBaseMesh> coded = stream::encode_base_mesh(d.base, o.base_coder);
  if (!coded.is_ok()) return coded.status();
  // Draco moved each vertex by at most half a quantization cell per axis.
  const double tolerance = 4.0 * bounding_box(d.base.positions).diagonal() /
                           std::ldexp(1.0, o.base_coder.quantization_bits);
  Result<BaseFaceMap> face_map = match_base_meshes(d.base, coded.value().decoded, tolerance);
  if (!face_map.is_ok()) return face_map.status();
  out.seconds.base_coding = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  const TriMesh& base = coded.value().decoded;
  auto hierarchy = SemiRegularHierarchy::build(static_cast<uint32_t>(base.positions.size()),
                                               base.triangles, o.stream.levels);
  if (!hierarchy.is_ok()) return hierarchy.status();
  const SurfaceLocator locator(d);
  RemeshOptions remesh_options;
  remesh_options.geometric_levels = o.geometric_levels;
  Result<Remesh> remeshed = remesh(d, locator, hierarchy.value(), face_map.value(), remesh_options);
  if (!remeshed.is_ok()) return remeshed.status();
  out.seconds.resampling = seconds_since(t0);

  out.base_vertices = base.positions.size();
  out.base_faces = base.triangles.size();
  out.base = std::move(coded).value();
  out.target = std::move(remeshed.value().positions);
  out.bbox = bounding_box(input.positions);
  return out;
}

Result<stream::EncodedStream> encode_prepared(const PreparedSemiwave& prepared,
                                              const SemiwaveRdOptions& options, double step) {
  stream::StreamInput stream_input;
  stream_input.base = prepared.base;
  stream_input.target = prepared.target;
  stream_input.bbox = prepared.bbox;
  stream_input.options = options.stream;
  stream_input.options.quantization = wavelet::recommended_quantization(step);
  return stream::encode_stream(stream_input);
}

std::unique_ptr<rd::RdCodec> make_semiwave_codec(const SemiwaveRdOptions& options) {
  return std::make_unique<SemiwaveCodec>(options);
}

}  // namespace semiwave::cli
