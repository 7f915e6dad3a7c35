// Semiwave as one codec of the rate-distortion suite (`semiwave rd`): builds the base domain,
// the Draco base mesh and the semi-regular remesh once, then runs the stream encoder at a sweep
// of quantization steps and reports every truncation point of each stream (after the base mesh,
// after each level) as the decoder library returns it from that prefix of the bytes.
#pragma once

#include <memory>
#include <vector>

#include "codec/encoder/param/parameterize.h"
#include "codec/encoder/rd/rd_codec.h"
#include "codec/encoder/stream/base_mesh_coder.h"
#include "codec/encoder/stream/stream_writer.h"

namespace semiwave::cli {

// The encoder's knobs (as `semiwave encode` has them); the quantization step is the sweep's.
struct SemiwaveRdOptions {
  int base_faces = 0;  // 0: automatic
  param::Weights weights = param::Weights::kShapePreserving;
  int geometric_levels = 0;      // remesh: levels sampled geometrically before parametric ones
  stream::StreamOptions stream;  // levels, transform, update; quantization.step is replaced
  stream::BaseMeshCoderOptions base_coder;
  // Normal-component steps relative to the bbox diagonal, one stream each.
  std::vector<double> steps = {1.0 / 256, 1.0 / 512, 1.0 / 1024, 1.0 / 2048, 1.0 / 4096};
};

std::unique_ptr<rd::RdCodec> make_semiwave_codec(const SemiwaveRdOptions& options = {});

// The step-independent part of the encoder, for sweeps and benchmarks: everything up to the
// quantizer, with the time of each stage (steady clock).
struct PreparedSemiwave {
  stream::CodedBaseMesh base;  // Draco bytes and the decoded base the hierarchy is built on
  std::vector<Vec3> target;    // finest-level remesh positions, hierarchy order
  BoundingBox bbox;            // of the input
  size_t base_vertices = 0, base_faces = 0;
  struct Seconds {
    double tiling = 0, straightening = 0, parameterization = 0;  // base domain's own split
    double base_domain = 0, base_coding = 0, resampling = 0;
  } seconds;
};
Result<PreparedSemiwave> prepare_semiwave(const TriMesh& input, const SemiwaveRdOptions& options);

// The stream for one step on a prepared mesh (closed loop, entropy coding, writing).
Result<stream::EncodedStream> encode_prepared(const PreparedSemiwave& prepared,
                                              const SemiwaveRdOptions& options, double step);

}  // namespace semiwave::cli
