// Subdivision wavelets in lifting form on a SemiRegularHierarchy: the synthesis the decoder
// runs (and the encoder's closed loop runs too, so both agree bit for bit), plus the local
// frames detail vectors are expressed in. Standard library only (decoder side).
//
// Level j (>= 1) is rebuilt from level j-1 ("coarse", V_{j-1} positions) and one detail
// vector per vertex new at level j (V_j - V_{j-1} of them, in the hierarchy's order):
//   1. frames:  F_o = local_frame(coarse) of the parent edge of new vertex o;
//   2. world:   d_o = F_o * local_o            (local = (normal, tangent, bitangent));
//   3. update:  x_e = c_e - U(d)_e             (only with WaveletUpdate::kEdgeEighth:
//                                                U(d)_e = 1/8 * sum of d_o over the new
//                                                vertices o on coarse edges incident to e);
//   4. predict: x_o = d_o + P(x_e)_o           (Loop / butterfly / linear stencil;
//                                                butterfly-normal also uses F_o; the crease
//                                                transforms take 1/2 (a + b) on crease edges,
//                                                tagged on the coarse level like F_o).
//   5. vertex:  x_e = c_e + w_e * sum(x_o - c_e) (only with WaveletUpdate::kLoopVertex, after
//                                                the predict from the NOT updated c: Loop's
//                                                even rule; see LevelStencil::vertex_weights).
// Analysis (encoder, codec/encoder/wavelet) runs the same steps backwards, so
// synthesis(analysis(x)) == x up to rounding whatever the stencils, and synthesis is exact
// for any coefficients. Frames use the coarse input only, so the decoder can derive them.
// Everything here is deterministic IEEE double arithmetic (the build uses -ffp-contract=off).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "codec/common/local_frame.h"
#include "codec/common/semi_regular.h"
#include "codec/common/status.h"
#include "codec/common/vec3.h"

namespace semiwave {

// kButterflyNormal (extension): the midpoint plus the normal component (in the frame of the
// new vertex) of the butterfly prediction's offset from it: butterfly's better normal
// prediction, linear's tangential one (remeshes sample a piecewise-linear parameterization,
// so the midpoint is the better tangential guess). No update with it (see synthesize_level).
// kLoopCrease / kButterflyNormalCrease (Hoppe et al. 1994's sharp edges): as kLoop /
// kButterflyNormal, except that a new vertex on a crease edge (is_crease_edge, tested on the
// coarse positions like the frames, so the decoder derives the tags and no bit is spent) is
// predicted by the boundary rule 1/2 (a + b). Neither takes an update: with one, the open-loop
// analysis would need the tags of the coarse level it is computing (a fixed point of the tags
// does not converge on the dev remeshes, spec/FORMAT.md 9.6).
enum class WaveletTransform : uint8_t {
  kLinear = 0,
  kLoop = 1,
  kButterfly = 2,
  kButterflyNormal = 3,
  kLoopCrease = 4,
  kButterflyNormalCrease = 5,
};  // on disk
inline constexpr WaveletTransform kLastWaveletTransform = WaveletTransform::kButterflyNormalCrease;

// kEdgeEighth: V-DMC's 1/8 of each edge's detail to its endpoints, before the predict.
// kLoopVertex: Loop's even (vertex) rule as a lifting step after the predict, so that zero
// details give exactly Loop subdivision (Loop transform only).
enum class WaveletUpdate : uint8_t { kNone = 0, kEdgeEighth = 1, kLoopVertex = 2 };  // on disk

// "linear", "loop", "butterfly", "butterfly-normal", "loop-crease", "butterfly-normal-crease".
const char* wavelet_transform_name(WaveletTransform transform);
// Whether the transform tags crease edges (4 and 5).
bool has_crease_rules(WaveletTransform transform);
// "none", "edge-eighth", "loop-vertex".
const char* wavelet_update_name(WaveletUpdate update);
// Whether synthesize_level accepts the pair: butterfly-normal and the crease transforms take
// no update, the Loop vertex rule only goes with the Loop transform.
bool is_valid_wavelet_pair(WaveletTransform transform, WaveletUpdate update);

// Weight w_n of Loop's vertex rule as a lifting step at an interior vertex with n incident
// edges: w_n = 8 beta_n / 5 with Loop's beta_n = (5/8 - (3/8 + cos(2 pi / n) / 4)^2) / n,
// computed as t = 0.375 + 0.25 * cos(2.0 * pi / n); (8.0 * ((0.625 - t * t) / n)) / 5.0.
// (With o_i = 3/8 (v + v_i) + 1/8 (v_{i-1} + v_{i+1}), v + w_n sum (o_i - v) is Loop's
// (1 - n beta) v + beta sum v_i.) 1 - n w_n = 8/5 t^2 is 0.1 at n = 3, 0.4 at n = 6 and
// tends to 0.625: always in (0, 1), so the step is invertible. Precondition: n >= 1.
double loop_vertex_weight(uint32_t valence);

// Connectivity-only data to go from level j-1 to level j: built once per level, reused for
// every synthesis/analysis of that level (cost and memory linear in level j's size).
struct LevelStencil {
  static constexpr uint32_t kNone = 0xffffffffu;
  WaveletTransform transform = WaveletTransform::kLinear;
  int level = 0;
  uint32_t coarse_count = 0;  // V_{j-1}
  uint32_t fine_count = 0;    // V_j
  // Prediction of new vertex o (0-based among the new): sum over
  // [predict_offsets[o], predict_offsets[o+1]) of predict_weights * coarse[predict_vertices].
  std::vector<uint32_t> predict_offsets, predict_vertices;
  std::vector<double> predict_weights;
  // Frame of new vertex o: coarse halfedge x -> y, its face's third vertex c, the twin
  // face's third vertex d (kNone on a boundary edge).
  std::vector<std::array<uint32_t, 4>> frame_vertices;
  // Update of coarse vertex e: the new vertices (0-based) on its incident coarse edges, in
  // [update_offsets[e], update_offsets[e+1]).
  std::vector<uint32_t> update_offsets, update_details;
  // Loop's vertex rule (WaveletUpdate::kLoopVertex), built only for that update (empty
  // otherwise): coarse vertex e becomes c_e + vertex_weights[e] * sum of (x_o - c_e) over the
  // new vertices o = vertex_details[i], i in [vertex_offsets[e], vertex_offsets[e+1]), in
  // increasing o. An interior vertex (no incident boundary edge) takes all n new vertices of
  // its incident edges with loop_vertex_weight(n); a vertex with exactly two incident boundary
  // edges takes the two new vertices on them with 1/4 (Loop's boundary rule 3/4 v + 1/8 (v_prev
  // + v_next)); any other vertex (several boundary fans) stays put: weight 0, empty range.
  std::vector<double> vertex_weights;
  std::vector<uint32_t> vertex_offsets, vertex_details;

  uint32_t new_count() const { return fine_count - coarse_count; }
};

// Precondition: 1 <= level <= hierarchy.levels(). Builds the stencils of `transform`:
//   linear: 1/2 (a + b);
//   Loop edge rule: 3/8 (a + b) + 1/8 (c + d); boundary edge 1/2 (a + b);
//   butterfly (Zorin et al. 1996): regular 10-point stencil when both ends are interior of
//     valence 6, the k = 3, 4, >= 5 stencils around irregular interior ends (averaged when
//     both are irregular, the interior one when the other end is on the boundary), the
//     4-point rule 9/16 (a + b) - 1/16 (a' + b') on boundary edges, and on an interior edge
//     between two boundary vertices the 10-point stencil with missing wing vertices
//     replaced by their parallelogram reflection.
// With update kLoopVertex it also builds the vertex rule lists (vertex_weights ...), which
// synthesis and analysis with that update need; other updates leave them empty (memory).
// Fails (kInvalidArgument) for a bad level or a pair is_valid_wavelet_pair refuses; kInternal
// if the hierarchy is inconsistent.
Result<LevelStencil> build_level_stencil(WaveletTransform transform,
                                         const SemiRegularHierarchy& hierarchy, int level,
                                         WaveletUpdate update = WaveletUpdate::kNone);

// The prediction P(x_e)_o of new vertex o from the even positions `even` (V_{j-1} of them),
// for the butterfly-normal transforms its frame, for the crease transforms its crease tag
// (compute_frames; ignored by the others). Shared by synthesis, analysis and the closed loop.
Vec3 predict_new_vertex(const LevelStencil& stencil, const LocalFrame& frame, bool crease,
                        const Vec3* even, uint32_t o);

// Frames of every new vertex of the stencil's level from the coarse positions and, if
// `crease` is given, the crease tag of its parent edge (1 = is_crease_edge; always 0 for a
// transform without crease rules or on a boundary edge). Precondition: coarse.size() ==
// stencil.coarse_count. Linear time; resizes *frames and *crease only.
void compute_frames(const LevelStencil& stencil, const std::vector<Vec3>& coarse,
                    std::vector<LocalFrame>* frames, std::vector<uint8_t>* crease = nullptr);

// Ok when `stencil` can run with `update`: a pair is_valid_wavelet_pair accepts, and for
// the Loop vertex rule a stencil built with it. Else kInvalidArgument, the message starting
// with `who` ("wavelet synthesis", "wavelet analysis"). Shared by synthesis and analysis.
Status check_stencil_update(const LevelStencil& stencil, WaveletUpdate update, const char* who);

// Level j from level j-1: fine gets V_j positions (its first V_{j-1} are the coarse
// positions moved by the update, exactly the coarse ones without update). local_details has
// one (normal, tangent, bitangent) vector per new vertex. Fails (kInvalidArgument) on size
// mismatches and on a pair is_valid_wavelet_pair refuses. Linear time; allocates only the
// frames (level-sized) and *fine.
Status synthesize_level(const LevelStencil& stencil, WaveletUpdate update,
                        const std::vector<Vec3>& coarse, const std::vector<Vec3>& local_details,
                        std::vector<Vec3>* fine);

// Convenience: builds the stencil of `level` then synthesizes (use the stencil form when
// rebuilding the same level repeatedly).
Status synthesize_level(WaveletTransform transform, const SemiRegularHierarchy& hierarchy,
                        int level, const std::vector<Vec3>& coarse,
                        const std::vector<Vec3>& local_details, std::vector<Vec3>* fine,
                        WaveletUpdate update = WaveletUpdate::kNone);

}  // namespace semiwave
