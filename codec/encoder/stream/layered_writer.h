// The format 2.0 writer (spec/FORMAT-2.md): the closed loop's integers at the finest step, sent
// as bit-plane units over every level, ordered by measured distortion decrease per byte and
// grouped into LAYR chunks whose ends are the stream's refinement points.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/common/quantization.h"
#include "codec/common/semi_regular_layout.h"
#include "codec/common/status.h"
#include "codec/common/vec3.h"
#include "format/layered_chunks.h"

namespace semiwave::stream {

struct LayeredOptions {
  // A chunk closes once it holds chunk_growth times the bytes before it (fine steps at low
  // rates, where a byte buys the most), or chunk_cap times the whole stream. 2.5 %: with base
  // units at step 1/8192 on the 9 dev meshes, bunny00's worst difference to separate encodes on
  // the rate grid went from -0.62 to -0.36 dB (a 1 KB unit at 2.8 bpv split), the others' worst
  // unchanged, for 0.3-1.0 % more bytes (then the parts of a unit split above the cap
  // re-learnt their models; in a plain stream they now continue them, spec/FORMAT-2.md 4.2)
  // and gaps between refinement points of at most 2.7-3.4 % of the stream (3.5 % gave
  // 3.5-4.9 %).
  double chunk_growth = 0.15;
  double chunk_cap = 0.025;
  // > 0: a unit of more than split_share times its chunk's share is sent in parts of about one
  // share, each continuing the models of the one before (spec/FORMAT-2.md 4.2), so that a
  // refinement point falls inside it (not in region streams). 0 (only units above chunk_cap
  // are split): at 1 on camel, elephant and mushroom (step 1/8192) the extra chunks' framing
  // moved the later points and camel's worst difference to separate encodes went -0.76 ->
  // -1.15 dB, elephant's unchanged.
  double split_share = 0;
  // Every unit split into this many groups of base faces (view-dependent streams; 1 = only
  // units above chunk_cap are split).
  uint32_t regions = 1;
  // With regions > 1: every LAYR chunk holds the units of one group only, and a region index
  // (rIDX: groups, boxes, chunk sizes) follows BASE, so a viewer can fetch by byte range the
  // chunks of the groups it sees (spec/FORMAT-2.md 4.3).
  bool region_index = false;
  // > 0: the stream ends (with DONE) at the last refinement point within this many bytes.
  uint64_t max_bytes = 0;
  // The units' order: each plane's distortion decrease measured by synthesis
  // (level_plane_distortion), or only the linear estimate from the basis weights.
  bool measured_plane_gains = true;
  int threads = 0;  // for the measurement (0: all cores; the stream does not depend on it)
};

struct LayeredStatistics {
  size_t header_bytes = 0;                // preamble and HEAD
  size_t base_bytes = 0;                  // the BASE chunk
  size_t index_bytes = 0;                 // the rIDX chunk (region streams only)
  std::vector<size_t> refinement_points;  // stream offset after each LAYR chunk written
  size_t units = 0;                       // units written
  size_t complete_bytes = 0;              // the stream's size without max_bytes
  // Of all units: the empirical conditional entropy of their bits under the coder's contexts
  // (per unit, adaptive-free), and the range-coded bytes they took (chunk headers excluded).
  double entropy_bytes = 0;
  size_t coded_bytes = 0;
};

// levels[j] (j = 1..J): the closed loop's integers, all at header's steps; with
// header.step_base > 0, levels[0] the base refinement's integers (x, y, z as normal, tangent,
// bitangent, steps step_base; one unit per plane over every face; not in a region stream);
// weights[j]: squared
// finest-level displacement per unit squared coefficient of level j (level_basis_energy);
// finest: the complete stream's finest-level positions (the region index's boxes);
// plane_distortion: level_plane_distortion's result, or empty for the linear estimate alone
// (with it, each plane's units share its measured decrease in proportion to their estimates,
// in which weights[j] cancels: any positive weights give the same order).
// Fails (kInvalidArgument) when a |q| reaches 2^30, sizes disagree, or max_bytes cannot hold
// the base mesh.
Result<std::vector<uint8_t>> write_layered_stream(
    const format::LayeredHeader& header, const std::vector<uint8_t>& draco_bytes,
    const SemiRegularLayout& layout, const std::vector<QuantizedLevel>& levels,
    const std::vector<double>& weights, const std::vector<Vec3>& finest,
    const std::vector<std::vector<double>>& plane_distortion, const LayeredOptions& options,
    LayeredStatistics* stats = nullptr);

}  // namespace semiwave::stream
