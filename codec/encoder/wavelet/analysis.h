// Wavelet analysis (encoder side): the exact inverse of synthesize_level in
// codec/common/wavelet.h, step by step backwards:
//   d_o = x_o - P(x_e);  c_e = x_e + U(d)_e (with update);  local_o = F_o(c)^T d_o,
// frames F (and, for the crease transforms, the crease tags) from the coarse result c, as
// the decoder will compute them. With the Loop vertex rule (kLoopVertex) the order flips:
// c_e = (x_e - w sum x_o) / (1 - k w) (boundary: 2 x_e - 1/2 (x_o1 + x_o2)), then
// d_o = x_o - P(c)_o. So synthesize_level(analyze_level(x)) == x up to a few ulps, whatever
// the stencils. Over several levels a crease tag (a threshold test) can flip where the
// reconstructed coarse level, a few ulps off, moves an edge's dot(n1, n2) across
// kCreaseCosine: the open-loop synthesize(analyze(x)) then differs from x there (not seen on
// the 9 dev remeshes); the closed loop runs the decoder's own synthesis and cannot.
#pragma once

#include <vector>

#include "codec/common/semi_regular.h"
#include "codec/common/status.h"
#include "codec/common/vec3.h"
#include "codec/common/wavelet.h"

namespace semiwave::wavelet {

// Level j -> level j-1 and the local details of level j's new vertices.
// Precondition: fine.size() == stencil.fine_count. Linear time.
Status analyze_level(const LevelStencil& stencil, WaveletUpdate update,
                     const std::vector<Vec3>& fine, std::vector<Vec3>* coarse,
                     std::vector<Vec3>* local_details);

// Full open-loop decomposition of the finest level (hierarchy.vertex_count(levels())
// positions): coarse[j] for j = 0..J (coarse[J] = finest), details[j] for j = 1..J
// (details[0] empty). Without update coarse[j] is the prefix of the finest positions; with
// kLoopVertex it is a Loop control mesh whose limit approximates the finest level (off the
// surface by amplified fine detail: 1 / (1 - k w) per level, up to 10 at valence 3).
struct Decomposition {
  std::vector<std::vector<Vec3>> coarse;
  std::vector<std::vector<Vec3>> details;
};
Result<Decomposition> analyze(WaveletTransform transform, WaveletUpdate update,
                              const SemiRegularHierarchy& hierarchy,
                              const std::vector<Vec3>& finest);

// Rebuilds the finest level from coarse[0] and all details (inverse of analyze).
Result<std::vector<Vec3>> synthesize(WaveletTransform transform, WaveletUpdate update,
                                     const SemiRegularHierarchy& hierarchy,
                                     const std::vector<Vec3>& base,
                                     const std::vector<std::vector<Vec3>>& details);

}  // namespace semiwave::wavelet
