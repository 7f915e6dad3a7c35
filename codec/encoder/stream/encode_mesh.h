// The whole encoder, mesh in, stream out: read -> base domain -> Draco base mesh -> remesh on
// the Draco-decoded base -> closed-loop wavelets -> stream. encode_mesh takes a TriMesh in
// memory (the rd suite, tests), encode_mesh_file files on both ends (`semiwave encode`).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"
#include "codec/encoder/base_domain/base_domain.h"
#include "codec/encoder/mesh/mesh_repair.h"
#include "codec/encoder/parallel/parallel_for.h"
#include "codec/encoder/param/parameterize.h"
#include "codec/encoder/stream/stream_writer.h"

namespace semiwave::stream {

// Remesh levels sampled geometrically by default (the seed's mix: geometric first, then
// parametric). Measured with `semiwave remesh -J 4 -G 0|3` (unquantized PSNR at level 4):
// camel 61.5 -> 65.0 dB, ChineseDragon-10kv 69.0 -> 69.8, fandisk 75.6 -> 75.8, mushroom
// 78.1 -> 78.5, bunny00 77 -> 78.2; it costs about 2x the remesh time (bunny00: 5 s in all).
inline constexpr int kDefaultGeometricLevels = 3;

// Stretch relaxation of the geometric levels' maps (RemeshOptions::stretch_iterations). Measured
// with `semiwave remesh -J 5 -G 3` on the 9 dev meshes (tests/codec/encoder/remesh
// "[.bench]"): 20 iterations lift camel 70.0 -> 84.5 dB (Hausdorff 1.00 -> 0.28 % of the
// diagonal), cow 54.1 -> 68.9, bones 69.2 -> 72.5, elephant 75.1 -> 76.5, and move the other five
// by at most 0.04 dB, at no measurable cost in time. `semiwave rd` on the 9 dev meshes (with the
// threshold below) against none, gain over the best alternative at 4 / 8 / 16 bpv: camel +4.1 /
// +6.7 / +7.4 dB, cow +2.0 / +5.7 / +7.7, elephant +1.6 / +0.3 / +0.5, bones 0 / +0.4 / +0.7;
// knot1, ChineseDragon-10kv unchanged (within 0.04); mushroom -1.5 at 8 bpv, bunny00 -0.76 at
// 2 bpv, fandisk -2.1 at 16 bpv.
inline constexpr int kDefaultStretchIterations = 20;
// Only maps whose scale-free L2 stretch exceeds this are relaxed: relaxing every map cost
// bunny00 5 % more bytes at the default step (-2.1 dB at 1 bpv in `semiwave rd`) for no PSNR.
inline constexpr double kDefaultStretchThreshold = 1.5;

// Draco position bits for the base mesh at normal step `step` (relative to the diagonal):
// clamp(ceil(log2(1 / step)) - 1, 8, 16). Base vertices are a few hundred of the finest
// level's vertices, so their error barely shows: `semiwave rd --base-bits 8|9|10|12` on camel
// and ChineseDragon-10kv (J = 4, steps 1/250..1/1000) moved PSNR by at most 0.15 dB at every
// level while 8 bits instead of 14 saves 250 bytes (0.2 bpv on a 10k-vertex mesh).
int base_bits_for_step(double step);

// Extra Draco bits when a component is its own base mesh (identity fallback): there the base
// vertices are a quarter of the finest level's vertices (J = 1), so their Draco error shows.
// No dev mesh takes that path; measured on the corpus's identity meshes at the default step
// (`semiwave encode --base-bits 10|12`, then decode and `semiwave compare`): anchor 77.6 -> 79.8
// dB for 1.06x the bytes, joint 79.7 -> 79.9 (1.06x), pipe 78.1 -> 79.2 (1.03x), u 76.9 -> 80.3
// (1.10x).
inline constexpr int kIdentityBaseExtraBits = 2;
bool has_identity_component(const BaseDomain& domain);

// The base domain's fidelity rounds (base_domain.h FidelityOptions) the encoder runs: up to 4
// rounds, a site in each chart whose L2 stretch or area share exceeds 2, asking for at most as
// many sites as the first tiling had. Measured with `semiwave rd` on the 9 dev meshes (J = 5,
// steps 1/256 to 1/32768) against no rounds: best PSNR / Hausdorff (% of the diagonal) cow
// 68.7 / 1.56 -> 83.6 / 0.27, elephant 76.3 / 0.39 -> 85.7 / 0.16, bones 72.2 / 0.48 -> 84.2 /
// 0.16, camel 84.2 / 0.35 -> 91.2 / 0.19; gain over the best alternative at 4 / 8 / 16 bpv cow
// +7.7 / +2.2 / +6.5 dB, bones +5.1 / +3.6 / +2.0, elephant +1.9 / +1.5 / +3.0; knot1,
// mushroom and fandisk (a site or two) within 0.3 dB. The price is a larger base (camel 274 ->
// 534 faces): camel -2.6 dB at 1 bpv, -0.7 at 4. Limits of 3 and half the sites: camel +0.5 dB
// over the best alternative at 1 bpv (-3.3 here), but its Hausdorff 0.35 % and bones 71.7 dB.
inline constexpr int kDefaultFidelityRounds = 4;
// The first sites where quadric decimation keeps vertices, half a site spacing apart at least
// (FidelityOptions::decimation_spacing). Measured with `semiwave rd --codecs semiwave
// --samples 20000` on the 9 dev meshes, same binary and run conditions, against farthest-point
// sites: gain over the best alternative at 1 / 2 / 4 / 8 / 16 bpv ChineseDragon-10kv +1.2 /
// +0.2 / +2.1 / -0.1 / -1.9 dB, mushroom at 2 / 4 / 8 +6.3 / +1.4 / +0.7, bones at 4 / 8 +0.6 /
// +4.4, elephant at 4 / 8 / 16 +1.7 / +0.6 / +0.5, cow +0.6 / +0.7 / +1.4, fandisk +0.4 to
// +1.1 everywhere, camel +0.9 at 4; fandisk's Hausdorff 0.262 -> 0.225 % of the diagonal,
// cow's 0.270 -> 0.251; cow's level 0 42.6 -> 44.1 dB (191 instead of 176 vertices). Losses:
// bunny00 -1.6 dB at 0.5 bpv, -1.7 at 4, -1.2 at 16 (still +4.7 to +9.1 over the alternatives
// up to 8 bpv), knot1 -1.7 at 2 and -0.4 at 4, bones -0.3 at 16 and its best PSNR 84.2 -> 83.8.
// Spacing 0.7 did worse than 0.5 on bunny00 at 0.5, 1, 8 and 16 bpv (better at 4: +9.7 dB).
inline constexpr double kDefaultDecimationSpacing = 0.5;
// Base edges flipped where the other diagonal fits the surface better (FidelityOptions::
// flip_ratio, flip_least_gain): the other diagonal's squared distance under 0.7 times the
// current one's, by at least the mean diamond's. Measured with `semiwave rd --codecs semiwave
// --steps 1/512,...,1/8192 --samples 20000` on the 9 dev meshes, same binary, against no flips:
// level 0 +0.08 (mushroom) to +2.46 dB (fandisk), the envelope of all prefixes and predictions
// higher by +0.18 to +1.12 dB on average over 0.5-8 bpv on 8 meshes (ChineseDragon-10kv -0.01).
// Ratios 0.5 and 0.85, and least gains 0, 0.5 and 2, did worse on at least one mesh (README).
inline constexpr double kDefaultFlipRatio = 0.7;
inline constexpr double kDefaultFlipLeastGain = 1.0;
// Three rounds of fits and flips per domain build (FidelityOptions::flip_passes; a diamond next
// to a flip is fitted again after its new neighbours are straightened, and may flip in turn).
// Same command against one round: level 0 +0.04 (ChineseDragon-10kv) to +1.49 dB (fandisk), the
// envelope's mean over 0.5-8 bpv from -0.09 (bunny00) to +0.70 dB (fandisk), +0.18 over the 9;
// bunny00's and knot1's flips end after 3 rounds, fandisk's after 5, and rounds until none is
// left gave +0.17. The later rounds refit only the diamonds the last one changed: bunny00's
// base domain takes 0.37 s more (2.9 -> 3.3 s).
inline constexpr int kDefaultFlipPasses = 3;
FidelityOptions default_fidelity();

// EncodeMeshOptions::stream.levels value: choose J with levels_for_mesh.
inline constexpr int kAutomaticLevels = -1;

// Refinement levels for an input of `input_faces` faces over a base of `base_faces`: the
// smallest J in [1, kMaxAutomaticLevels] whose finest level has at least
// kFinestFacesPerInputFace times the input's faces, so the remesh can hold the input's detail,
// but not past kMaxAutomaticFinestFaces when kMinFinestFacesPerInputFace times the input fits
// under it (the corpus's cheese.off, genus 133: a 6,500-face base gets J = 3, 416k faces, not
// J = 4, 1.7M faces; the 4x rule before gave it J = 2); J = 1 when the base is the input itself
// (identity fallback, component_domains.h). A larger J
// costs encoding time and decoder memory, not rate (a J = 4 stream is a prefix of the J = 5
// one, but for 16 header bytes); J = 6 (1M faces from a 250-face base) is left to --levels.
// The rule gives J = 5 for every dev mesh. Measured (`semiwave remesh -G 3` with the encoder's
// defaults, unquantized): bones 75.6 -> 84.4 dB from J = 4 to 5 (121k -> 485k faces over its
// 474-face base, i.e. 28x -> 112x its 4.3k faces; the factor 4 used before gave J = 4 to every
// mesh whose base had grown); `semiwave rd` at J = 5 instead of 4: best PSNR knot1 75.0 -> 84.1
// dB, mushroom 78.1 -> 87.9, fandisk 75.4 -> 84.6, at 8 bpv +0.3 to +0.5 dB.
// Inputs finer than that finest level (beyond the dev set; bunny00's 75k faces get 262k) get
// the smallest J whose finest level has at least the input's faces, within the format's J <= 12
// and the decoder's default face limit (2^26, swv_decoder_limits): the finest level is never
// coarser than the input. The dev meshes keep J = 5.
inline constexpr int kMaxAutomaticLevels = 5;
inline constexpr uint64_t kFinestFacesPerInputFace = 32;
inline constexpr uint64_t kMinFinestFacesPerInputFace = 4;
inline constexpr uint64_t kMaxAutomaticFinestFaces = uint64_t{1} << 20;
inline constexpr int kMaxStreamLevels = 12;
inline constexpr uint64_t kMaxDecodableFinestFaces = uint64_t{1} << 26;
int levels_for_mesh(size_t input_faces, size_t base_faces);

// One level more than levels_for_mesh where the step asks for it (automatic levels only): when
// the remesh at J is farther from the input than the normal step (RMS of the one-sided distance
// input -> remesh over kRemeshErrorSamples area-uniform points of the input, relative to the
// diagonal, above kRemeshErrorPerStep times the step), the quantizer's error (about step /
// sqrt(12) along the normal) is a small part of the distance and finer steps buy almost
// nothing; J + 1 has about a third of the remesh's distance. Taken only while J + 1's finest
// level has at most kMaxStepLevelFinestFaces faces. At the default step (1/2048) no dev mesh
// takes it; at 1/32768, where the rd driver's best points are, all but camel do. Measured
// with `semiwave rd MESH --codecs semiwave --samples 20000` on the 9 dev meshes (README, "What
// bought what"): best point ChineseDragon-10kv 79.9 -> 88.3 dB (its J = 5 remesh: 79.7 dB, RMS
// 1.0e-4 of the diagonal, 3.4 steps of 1/32768), cow 85.2 -> 93.5 dB with Hausdorff 0.251 ->
// 0.100 % of the diagonal, the other six that take it +7.3 to +8.5 dB; the gains over the best
// alternative at 0.5-16 bpv unchanged to 0.01 dB (a prefix to level J is the J-level stream's
// plus 16 header bytes). The measurement costs an AABB tree over the finest level; level J - 1
// is measured first (a quarter of the faces) and, when within the bound, J is not measured: at
// the default step the streams are byte for byte those without the rule, and `semiwave encode`
// spends 0.1-0.5 s more in the remesh stage (medians of 3 at load 3: bunny00 2.0 -> 2.5 s,
// ChineseDragon-10kv 1.3 -> 1.5).
inline constexpr double kRemeshErrorPerStep = 1.0;
inline constexpr uint64_t kMaxStepLevelFinestFaces = uint64_t{1} << 22;
inline constexpr size_t kRemeshErrorSamples = 20000;
// RMS of the distance from kRemeshErrorSamples area-uniform points of `input` (fixed seed) to
// `remesh`, relative to `diagonal`. Deterministic.
double remesh_rms_to_input(const TriMesh& input, const TriMesh& remesh, double diagonal);

// Automatic base size (EncodeMeshOptions::base_faces 0): the tiling's own (about 250 faces,
// voronoi_tiling.h) while J <= kMaxLevelsOverAutomaticBase over it reaches the input's faces;
// beyond, kBaseFacesMargin times the faces that J = kMaxLevelsOverAutomaticBase needs, so the
// finest level stays at most a few times the input (J = 8 over 250 faces would be 16.8M faces
// for a 4.8M-face scan) and the charts' solves, which cost more than linearly in a chart's
// size, stay bounded. 0 means "the tiling's automatic size". The dev meshes (at most 75k faces)
// keep their bases.
inline constexpr int kMaxLevelsOverAutomaticBase = 6;
inline constexpr double kBaseFacesMargin = 1.25;  // the tiling lands near, not at, its target
inline constexpr size_t kAutomaticBaseFaces = 250;
int automatic_base_faces(size_t input_faces);

// Format 2.0's coarse base: the bits a separate encode at step 1/512 gives its base
// (base_bits_for_step), so a stream's first refinement point comes as early as that encode's.
// Measured against 12-bit bases at step 1/8192 on the 9 dev meshes (README, "One stream for
// every rate").
inline constexpr int kDefaultCoarseBaseBits = 8;

struct EncodeMeshOptions {
  int base_faces = 0;  // 0: automatic (automatic_base_faces)
  param::Weights weights = param::Weights::kShapePreserving;
  FidelityOptions fidelity = default_fidelity();  // base domain: sites where charts are poor
  // remesh: levels sampled geometrically before parametric ones (capped at J)
  int geometric_levels = kDefaultGeometricLevels;
  int stretch_iterations = kDefaultStretchIterations;  // remesh: geometric maps' stretch relaxation
  double stretch_threshold = kDefaultStretchThreshold;  // ... of maps stretched beyond this
  double psnr = 0;  // > 0: derive the step from this PSNR target (dB) instead
  StreamOptions stream = automatic_levels();  // levels kAutomaticLevels: levels_for_mesh
  // quantization_bits 0 (the default here): base_bits_for_step(stream.quantization.step).
  BaseMeshCoderOptions base_coder = automatic_base_bits();
  // Format 2.0 plain streams (one group, measured plane gains, no lifting update): BASE codes
  // the base with this many bits, and base units (spec/FORMAT-2.md 3.3) refine it to
  // base_coder's in the units' order; 0, or not fewer bits than base_coder's: no base units
  // (nor when Draco cannot code the base with so few bits in the same order).
  int coarse_base_bits = kDefaultCoarseBaseBits;
  // Threads for the base domain's tiles and charts and the remesh's regions (0: all cores); the
  // stream is the same for every count. step_progress (may be empty) reports progress within
  // those stages ("tiles", "charts", "level 2 regions", ...), from any of the threads.
  int threads = 0;
  parallel::StepProgress step_progress;

  static StreamOptions automatic_levels() {
    StreamOptions o;
    o.levels = kAutomaticLevels;
    return o;
  }
  static BaseMeshCoderOptions automatic_base_bits() {
    BaseMeshCoderOptions o;
    o.quantization_bits = 0;
    return o;
  }
};

struct StageSeconds {
  double read = 0, base_domain = 0, base_coding = 0, remesh = 0, closed_loop = 0, entropy = 0,
         write = 0;
};

struct MeshEncoding {
  EncodedStream stream;
  TriMesh decoded_base;  // level 0 as every decoder has it
  int base_bits = 0;     // Draco position bits of the base mesh
  int levels = 0;        // J (resolved when automatic)
  size_t input_vertices = 0, input_faces = 0;
  StageSeconds seconds;
  RepairReport repairs;  // encode_mesh_file: what repair_mesh changed in the file's mesh
  std::vector<ComponentDomain> domain_components;  // the base domain's path per component
  size_t fidelity_sites = 0;  // sites the base domain's fidelity rounds added (BaseDomain::stats)
};

// Called at the start of each stage ("base domain", "remesh", ...) with its index and the
// number of stages, for a progress display.
using ProgressFunction = std::function<void(const char* stage, int index, int count)>;

// The stages before the quantizer (base domain, Draco base mesh, remesh on the Draco-decoded
// base), for encode_mesh and for sweeps that encode one mesh at many steps. The base domain
// depends on the input and base_faces/weights only; sweeps build it once.
Result<BaseDomain> build_encoder_domain(const TriMesh& input, const EncodeMeshOptions& options);

struct PreparedMesh {
  // base, target, bbox filled; options = EncodeMeshOptions::stream with levels resolved
  StreamInput stream_input;
  BaseDomain::Seconds base_domain_stages;          // the base domain's own split of its time
  std::vector<ComponentDomain> domain_components;  // the base domain's path per component
  size_t fidelity_sites = 0;  // sites the base domain's fidelity rounds added (BaseDomain::stats)
  StageSeconds seconds;       // base_domain, base_coding, remesh
  int base_bits = 0;          // Draco position bits the base was coded with
  // Automatic levels: levels_for_mesh's J, and the remesh's distance at that J
  // (remesh_rms_to_input; 0 when not measured: level J - 1 was already within the bound).
  int rule_levels = 0;
  double rule_remesh_rms = 0;
};
Result<PreparedMesh> prepare_mesh(const TriMesh& input, const EncodeMeshOptions& options,
                                  const ProgressFunction& progress = {});
// The same from a domain build_encoder_domain made for `input` (seconds.base_domain stays 0).
Result<PreparedMesh> prepare_mesh(const TriMesh& input, const BaseDomain& domain,
                                  const EncodeMeshOptions& options,
                                  const ProgressFunction& progress = {});

Result<MeshEncoding> encode_mesh(const TriMesh& input, const EncodeMeshOptions& options,
                                 const ProgressFunction& progress = {});

// Reads `input_path` (any format read_mesh takes) and repairs it (read_mesh_for_codec: welds,
// drops degenerate and duplicate faces, splits non-manifold elements, orients; counted in
// MeshEncoding::repairs), encodes, writes the stream to `output_path` (unless empty).
Result<MeshEncoding> encode_mesh_file(const std::string& input_path, const std::string& output_path,
                                      const EncodeMeshOptions& options,
                                      const ProgressFunction& progress = {});

}  // namespace semiwave::stream
