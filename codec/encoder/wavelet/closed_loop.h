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
