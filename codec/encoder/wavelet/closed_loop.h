// Closed-loop wavelet coding (encoder side): the details of level j are computed against the
// decoder's own reconstruction of level j-1 (the Draco-decoded base, then dequantized
// coefficients run through the decoder's synthesize_level), so quantization errors do not
// accumulate down the levels. The reconstruction returned is bit for bit what a decoder
// computes from the same integers, steps and base (it IS the decoder's code path).
//
// Without update (recommended, the default of the stream): every vertex's final error is its
// own coefficient's quantization error, |error| <= (1/2 + deadzone) sqrt(dn^2 + 2 dt^2) for
// a vertex new at level j (dn, dt: that level's steps); base vertices keep the base coder's
// error. With WaveletUpdate::kEdgeEighth the coarse targets come from the open-loop analysis
// (so the base to give Draco is analyze(...).coarse[0]); the details of level j solve
// x_o = d_o + P(c_hat - U(d)) by three fixed-point sweeps on the decoder's c_hat before
// quantization; the even vertices then still move by U(quantization error) at every finer
// level, so the error grows (slowly) with J.
// With WaveletUpdate::kLoopVertex (Loop only) the targets are the open-loop coarse levels
// too, and d_o = target_o - P(c_hat)_o exactly (the predict reads the not-updated c_hat).
// Errors e = reconstruction - target then follow, per level j, e_o = quantization error
// (|e_o| <= q_j = (1/2 + deadzone) sqrt(dn^2 + 2 dt^2)) and, at an even vertex with rule
// weight w over k new vertices, e_e <- (1 - k w) e_e + w sum e_o: a convex combination, so a
// vertex born at level i ends with |e| <= r^(J-i) |e_i| + (1 - r^(J-i)) max_{i<l<=J} q_l,
// r = 1 - k w its contraction (valence 3: 0.1, 6: 0.4, large: -> 0.625; boundary 1/2;
// vertices the rule leaves alone: 1). So |e| <= max_{l>=i} q_l for every vertex born at
// level i >= 1, and a base vertex's initial error (decoded base - analyze(...).coarse[0])
// decays by r per level. Which base to code: the open-loop coarse[0] gives the smallest final
// error, but it is a Loop control mesh that inverse subdivision pushes off the surface by up
// to 10x per level (valence 3): 34 bbox diagonals on bunny00 at J = 5 (bench-wavelet), so the
// decoded coarse levels are useless previews. The remesh's own base vertices (what
// stream::encode_mesh gives Draco) keep level j within 0.15, 0.05, 0.02, 0.004 diagonals
// (bunny00, J = 5, levels 1..4), cost no more bits, and only leave base vertices up to
// r^J |e_0| off at the finest level (1.5e-3 diagonal there).
#pragma once

#include <vector>

#include "codec/common/quantization.h"
#include "codec/common/semi_regular.h"
#include "codec/common/status.h"
#include "codec/common/wavelet.h"

namespace semiwave::wavelet {

struct ClosedLoopResult {
  std::vector<QuantizedLevel> levels;             // [j] for j = 1..J; [0] empty
  std::vector<std::vector<Vec3>> reconstruction;  // [j] for j = 0..J; [0] = decoded base
};

// decoded_base: V_0 positions as the decoder has them; target: V_J finest positions (the
// remesh, in the hierarchy's order); steps: [j] for level j (derive_steps). Fails
// (kInvalidArgument) on size mismatches or invalid steps. Cost: linear in the finest level.
Result<ClosedLoopResult> encode_closed_loop(const SemiRegularHierarchy& hierarchy,
                                            const std::vector<Vec3>& decoded_base,
                                            const std::vector<Vec3>& target,
                                            WaveletTransform transform, WaveletUpdate update,
                                            const std::vector<ComponentSteps>& steps,
                                            double deadzone);

}  // namespace semiwave::wavelet
