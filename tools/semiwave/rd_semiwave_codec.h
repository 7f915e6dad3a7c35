// Semiwave as one codec of the rate-distortion suite (`semiwave rd`): builds the base domain,
// the Draco base mesh and the semi-regular remesh once, then runs the stream encoder at a sweep
// of quantization steps and reports every truncation point of each stream (after the base mesh,
// after each level) as the decoder library returns it from that prefix of the bytes.
#pragma once

#include <memory>
#include <vector>

#include "codec/encoder/rd/rd_codec.h"
#include "tools/semiwave/encode_pipeline.h"

namespace semiwave::cli {

struct SemiwaveRdOptions {
  EncodeMeshOptions encode;  // base domain, levels, transform; its step is replaced by the sweep
  // Normal-component steps relative to the bbox diagonal, one stream each.
  std::vector<double> steps = {1.0 / 256, 1.0 / 512, 1.0 / 1024, 1.0 / 2048, 1.0 / 4096};
};

std::unique_ptr<rd::RdCodec> make_semiwave_codec(const SemiwaveRdOptions& options = {});

}  // namespace semiwave::cli
