// Semiwave as one codec of the rate-distortion suite (`semiwave rd`): builds the base domain,
// the Draco base mesh and the semi-regular remesh once, then runs the stream encoder at a sweep
// of quantization steps and reports every truncation point of each stream (after the base mesh,
// after each level) as the decoder library returns it from that prefix of the bytes.
#pragma once

#include <memory>
#include <vector>

#include "codec/encoder/rd/rd_codec.h"
#include "codec/encoder/param/parameterize.h"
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

}  // namespace semiwave::cli
