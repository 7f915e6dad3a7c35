#include "tools/semiwave/rd_semiwave_codec.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "codec/decoder/semiwave_decoder.hpp"
#include "codec/encoder/stream/encode_mesh.h"
#include "codec/encoder/stream/stream_writer.h"
#include "codec/encoder/wavelet/quantize.h"
#include "format/container.h"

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
    // The base domain does not depend on the step: build it once. The base mesh's Draco bits
    // (and so the remesh on the decoded base) do.
    const auto t0 = std::chrono::steady_clock::now();
    Result<BaseDomain> domain = stream::build_encoder_domain(input, encode_options(options_));
    if (!domain.is_ok()) return domain.status();
    const double domain_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (double step : options_.steps) {
      Result<PreparedSemiwave> prepared = prepare_semiwave(input, domain.value(), options_, step);
      if (!prepared.is_ok()) return prepared.status();
      prepared.value().seconds.base_domain = domain_seconds;
      Result<stream::EncodedStream> encoded = encode_prepared(prepared.value(), options_, step);
      if (!encoded.is_ok()) return encoded.status();
      Status reported =
          report_truncations(encoded.value(), step_name(step), options_.predicted, sink);
      if (!reported.is_ok()) return reported;
    }
    return Status::ok();
  }

 private:
  // Feeds the stream to the decoder library one level at a time, as a viewer receives it, and
  // reports the mesh it can show after each level's last byte.
  // With `predicted`, each prefix short of level J is also reported as the finest level the
  // decoder predicts from it (swv_decoder_predicted_mesh: missing coefficients taken as zero),
  // as setting "<setting> predicted", after the setting's own states.
  static Status report_truncations(const stream::EncodedStream& encoded, const std::string& setting,
                                   bool predicted, const rd::StateSink& sink) {
    const stream::StreamStatistics& stats = encoded.stats;
    Decoder decoder;
    size_t fed = 0;
    size_t end = stats.preamble_and_header_bytes;
    double decode_seconds = 0;
    std::vector<rd::DecodedState> predictions;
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
      state.mesh = to_mesh(xyz, indices);
      const int finest = static_cast<int>(stats.level_bytes.size()) - 1;
      if (predicted && static_cast<int>(level) < finest) {
        const auto t1 = std::chrono::steady_clock::now();
        s = decoder.predicted_mesh(finest, &xyz, &indices);
        if (s != SWV_OK) {
          return Status(StatusCode::kInternal, "predicted level " + std::to_string(finest) +
                                                   " after level " + std::to_string(level) + ": " +
                                                   swv_decoder_error_name(s));
        }
        rd::DecodedState p;
        p.setting = setting + " predicted";
        p.level = state.level;
        p.bytes = state.bytes;
        p.decode_seconds =
            decode_seconds +
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
        p.mesh = to_mesh(xyz, indices);
        predictions.push_back(std::move(p));
      }
      sink(std::move(state));
    }
    for (rd::DecodedState& p : predictions) sink(std::move(p));
    return Status::ok();
  }

 public:
  static TriMesh to_mesh(const std::vector<double>& xyz, const std::vector<uint32_t>& indices) {
    TriMesh mesh;
    mesh.positions.resize(xyz.size() / 3);
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
      mesh.positions[v] = {xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]};
    }
    mesh.triangles.resize(indices.size() / 3);
    for (size_t f = 0; f < mesh.triangles.size(); ++f) {
      mesh.triangles[f] = {indices[3 * f], indices[3 * f + 1], indices[3 * f + 2]};
    }
    return mesh;
  }

 private:
  SemiwaveRdOptions options_;
};

// One format 2.0 stream per step; each LAYR chunk's end is a state.
class SemiwaveLayersCodec : public rd::RdCodec {
 public:
  explicit SemiwaveLayersCodec(SemiwaveRdOptions options) : options_(std::move(options)) {
    options_.stream.writer.format_major = format::kLayeredMajorVersion;
  }
  std::string name() const override { return "semiwave-layers"; }

  Status run(const TriMesh& input, const rd::StateSink& sink) const override {
    Result<BaseDomain> domain = stream::build_encoder_domain(input, encode_options(options_));
    if (!domain.is_ok()) return domain.status();
    for (double step : options_.steps) {
      Result<PreparedSemiwave> prepared = prepare_semiwave(input, domain.value(), options_, step);
      if (!prepared.is_ok()) return prepared.status();
      Result<stream::EncodedStream> encoded = encode_prepared(prepared.value(), options_, step);
      if (!encoded.is_ok()) return encoded.status();
      const stream::EncodedStream& e = encoded.value();
      const int finest = prepared.value().levels;
      Decoder decoder;
      size_t fed = 0;
      double seconds = 0;
      std::vector<size_t> points = {e.stats.preamble_and_header_bytes + e.stats.level_bytes[0]};
      points.insert(points.end(), e.stats.refinement_points.begin(),
                    e.stats.refinement_points.end());
      for (size_t i = 0; i < points.size(); ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        const swv_status fed_status = decoder.feed(e.bytes.data() + fed, points[i] - fed);
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        fed = points[i];
        // The finest level predicted from the prefix, then every coarser level as the prefix
        // has it: a viewer may show any of them, as the separate streams' envelope counts
        // each prefix's own level and its prediction (on CAD shapes the coarse levels, whose
        // flat triangles keep the creases, beat the butterfly-smoothed prediction).
        for (int level = finest; level >= 0; --level) {
          std::vector<double> xyz;
          std::vector<uint32_t> indices;
          const auto t1 = std::chrono::steady_clock::now();
          swv_status s = fed_status;
          if (s == SWV_OK) s = decoder.predicted_mesh(level, &xyz, &indices);
          if (level == finest) {
            seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
          }
          if (s != SWV_OK) {
            return Status(StatusCode::kInternal, "decoder on a " + std::to_string(points[i]) +
                                                     "-byte prefix: " + decoder.error_message());
          }
          rd::DecodedState state;
          state.setting = "layers " + step_name(step);
          if (level != finest) state.setting += " level " + std::to_string(level);
          state.level = static_cast<int>(i);
          state.bytes = points[i];
          state.decode_seconds = seconds;
          state.mesh = SemiwaveCodec::to_mesh(xyz, indices);
          sink(std::move(state));
        }
      }
    }
    return Status::ok();
  }

 private:
  SemiwaveRdOptions options_;
};

}  // namespace

std::unique_ptr<rd::RdCodec> make_semiwave_layers_codec(const SemiwaveRdOptions& options) {
  return std::make_unique<SemiwaveLayersCodec>(options);
}

stream::EncodeMeshOptions encode_options(const SemiwaveRdOptions& o) {
  // Exactly the knobs of `semiwave encode` (stream::prepare_mesh).
  stream::EncodeMeshOptions encode;
  encode.base_faces = o.base_faces;
  encode.weights = o.weights;
  encode.fidelity = o.fidelity;
  encode.geometric_levels = o.geometric_levels;
  encode.stretch_iterations = o.stretch_iterations;
  encode.stretch_threshold = o.stretch_threshold;
  encode.stream = o.stream;
  encode.base_coder = o.base_coder;
  encode.coarse_base_bits = o.coarse_base_bits;
  return encode;
}

Result<PreparedSemiwave> prepare_semiwave(const TriMesh& input, const SemiwaveRdOptions& o,
                                          double step) {
  const auto t0 = std::chrono::steady_clock::now();
  Result<BaseDomain> domain = stream::build_encoder_domain(input, encode_options(o));
  if (!domain.is_ok()) return domain.status();
  const double domain_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Result<PreparedSemiwave> prepared = prepare_semiwave(input, domain.value(), o, step);
  if (prepared.is_ok()) prepared.value().seconds.base_domain = domain_seconds;
  return prepared;
}

Result<PreparedSemiwave> prepare_semiwave(const TriMesh& input, const BaseDomain& domain,
                                          const SemiwaveRdOptions& o, double step) {
  stream::EncodeMeshOptions encode = encode_options(o);
  encode.stream.quantization = wavelet::recommended_quantization(step);
  Result<stream::PreparedMesh> prepared = stream::prepare_mesh(input, domain, encode);
  if (!prepared.is_ok()) return prepared.status();
  stream::PreparedMesh& p = prepared.value();
  PreparedSemiwave out;
  out.seconds.tiling = p.base_domain_stages.tiling;
  out.seconds.straightening = p.base_domain_stages.straightening;
  out.seconds.parameterization = p.base_domain_stages.parameterization;
  out.seconds.base_coding = p.seconds.base_coding;
  out.seconds.resampling = p.seconds.remesh;
  out.base_vertices = p.stream_input.base.decoded.positions.size();
  out.base_faces = p.stream_input.base.decoded.triangles.size();
  out.base_bits = p.base_bits;
  out.levels = p.stream_input.options.levels;
  out.base = std::move(p.stream_input.base);
  out.base_refinement = std::move(p.stream_input.base_refinement);
  out.target = std::move(p.stream_input.target);
  out.bbox = p.stream_input.bbox;
  return out;
}

Result<stream::EncodedStream> encode_prepared(const PreparedSemiwave& prepared,
                                              const SemiwaveRdOptions& options, double step) {
  stream::StreamInput stream_input;
  stream_input.base = prepared.base;
  stream_input.base_refinement = prepared.base_refinement;
  stream_input.target = prepared.target;
  stream_input.bbox = prepared.bbox;
  stream_input.options = options.stream;
  stream_input.options.levels = prepared.levels;
  stream_input.options.quantization = wavelet::recommended_quantization(step);
  if (options.tangent_ratio > 0)
    stream_input.options.quantization.tangent_ratio = options.tangent_ratio;
  return stream::encode_stream(stream_input);
}

std::unique_ptr<rd::RdCodec> make_semiwave_codec(const SemiwaveRdOptions& options) {
  return std::make_unique<SemiwaveCodec>(options);
}

}  // namespace semiwave::cli
