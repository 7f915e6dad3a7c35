// Semiwave as one codec of the rate-distortion suite (`semiwave rd`): builds the base domain,
// the Draco base mesh and the semi-regular remesh once, then runs the stream encoder at a sweep
// of quantization steps and reports every truncation point of each stream (after the base mesh,
// after each level) as the decoder library returns it from that prefix of the bytes.
#pragma once

#include <memory>
#include <vector>

#include "codec/encoder/base_domain/base_domain.h"
#include "codec/encoder/param/parameterize.h"
#include "codec/encoder/rd/rd_codec.h"
#include "codec/encoder/stream/base_mesh_coder.h"
#include "codec/encoder/stream/encode_mesh.h"
#include "codec/encoder/stream/stream_writer.h"

namespace semiwave::cli {

// The encoder's knobs (as `semiwave encode` has them); the quantization step is the sweep's.
struct SemiwaveRdOptions {
  int base_faces = 0;  // 0: automatic
  param::Weights weights = param::Weights::kShapePreserving;
  FidelityOptions fidelity = stream::default_fidelity();
  // remesh: levels sampled geometrically before parametric ones
  int geometric_levels = stream::kDefaultGeometricLevels;
  int stretch_iterations = stream::kDefaultStretchIterations;
  double stretch_threshold = stream::kDefaultStretchThreshold;
  // levels (kAutomaticLevels: stream::levels_for_mesh), transform, update; quantization.step
  // is replaced by the sweep's
  stream::StreamOptions stream = stream::EncodeMeshOptions::automatic_levels();
  // quantization_bits 0: stream::base_bits_for_step of each step (as `semiwave encode`)
  stream::BaseMeshCoderOptions base_coder = stream::EncodeMeshOptions::automatic_base_bits();
  int coarse_base_bits = stream::kDefaultCoarseBaseBits;  // format 2.0's base units
  // Also report every prefix short of J as the decoder's prediction of level J from it.
  bool predicted = true;
  double tangent_ratio = 0;  // > 0: overrides recommended_quantization's tangential ratio
  // Normal-component steps relative to the bbox diagonal, one stream each. Down to 1/32768 so
  // the curve goes on rising at high rates (bunny00 at J = 5: 85.5 dB at 1/8192 and 5.8 bpv,
  // 87.6 at 1/16384 and 9.8 bpv, 88.2 at 1/32768 and 15.2 bpv).
  std::vector<double> steps = {1.0 / 256,  1.0 / 512,  1.0 / 1024,  1.0 / 2048,
                               1.0 / 4096, 1.0 / 8192, 1.0 / 16384, 1.0 / 32768};
};

// The encoder options `semiwave encode` would use for these knobs.
stream::EncodeMeshOptions encode_options(const SemiwaveRdOptions& options);

std::unique_ptr<rd::RdCodec> make_semiwave_codec(const SemiwaveRdOptions& options = {});
// Codec "semiwave-layers": one format 2.0 stream per step of options.steps (normally one, the
// finest), every refinement point reported as the decoder's finest level predicted from that
// prefix (swv_decoder_predicted_mesh of level J; setting "layers step S") and as each coarser
// level j as the prefix has it (setting "layers step S level j"), `level` = the point's index.
std::unique_ptr<rd::RdCodec> make_semiwave_layers_codec(const SemiwaveRdOptions& options);

// The encoder up to the quantizer for one step (the step picks the base mesh's Draco bits),
// for sweeps and benchmarks, with the time of each stage (steady clock).
struct PreparedSemiwave {
  stream::CodedBaseMesh base;  // Draco bytes and the decoded base the hierarchy is built on
  stream::BaseRefinement base_refinement;  // format 2.0's base units (step 0: none)
  std::vector<Vec3> target;                // finest-level remesh positions, hierarchy order
  BoundingBox bbox;                        // of the input
  size_t base_vertices = 0, base_faces = 0;
  int base_bits = 0;  // Draco position bits of the base
  int levels = 0;     // J, resolved
  struct Seconds {
    double tiling = 0, straightening = 0, parameterization = 0;  // base domain's own split
    double base_domain = 0, base_coding = 0, resampling = 0;
  } seconds;
};
Result<PreparedSemiwave> prepare_semiwave(const TriMesh& input, const SemiwaveRdOptions& options,
                                          double step);
// The same on a base domain stream::build_encoder_domain made for `input` (sweeps build it
// once; seconds.base_domain and its split are then the domain's own).
Result<PreparedSemiwave> prepare_semiwave(const TriMesh& input, const BaseDomain& domain,
                                          const SemiwaveRdOptions& options, double step);

// The stream for one step on a prepared mesh (closed loop, entropy coding, writing).
Result<stream::EncodedStream> encode_prepared(const PreparedSemiwave& prepared,
                                              const SemiwaveRdOptions& options, double step);

}  // namespace semiwave::cli
