// Wavelet synthesis of one level straight from the lattice (the decoder's path): the same
// arithmetic as synthesize_level (spec/ALGORITHM-wavelet.md), term for term and in the same
// order, so the output is bit-identical, but with the connectivity implicit. Per base face,
// the coarse level's vertex indices go into a small grid padded with one row of each
// neighbouring face; every new vertex whose parent edge touches neither a base vertex nor
// the boundary reads its stencil (x, y, c, d and the four wings) from that grid, the few
// others take butterfly_stencil.h over LatticeAdjacency. Nothing level-sized is allocated
// except the output, and base faces are independent, so they can go to several threads
// with identical results.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/common/quantization.h"
#include "codec/common/semi_regular_layout.h"
#include "codec/common/status.h"
#include "codec/common/vec3.h"
#include "codec/common/wavelet.h"

namespace semiwave {

// One level's quantized coefficients, one per new vertex in the hierarchy's order; the
// local detail of new vertex o is (normal[o] * steps.normal, tangent[o] * steps.tangent,
// bitangent[o] * steps.tangent), or zero when `normal` is null (prediction only).
struct LevelCoefficients {
  const int32_t* normal = nullptr;
  const int32_t* tangent = nullptr;
  const int32_t* bitangent = nullptr;
  ComponentSteps steps;
};

// Whether synthesize_lattice_level runs this pair: every transform, no update (the updates
// keep the explicit LevelStencil path).
bool lattice_synthesis_supports(WaveletTransform transform, WaveletUpdate update);

// Level `level` (1..layout.levels()) from coarse (V_{level-1} positions): fine gets V_level
// positions. `threads` >= 1 splits the base faces into that many contiguous groups (ignored,
// one group, where the build has no threads); the result does not depend on it. Fails
// (kInvalidArgument) on a bad level, size or unsupported transform; kMalformedInput when a
// position comes out non-finite (fine is complete either way).
Status synthesize_lattice_level(const SemiRegularLayout& layout, WaveletTransform transform,
                                int level, const std::vector<Vec3>& coarse,
                                const LevelCoefficients& coefficients, std::vector<Vec3>* fine,
                                int threads = 1);

// Whether this build can run synthesize_lattice_level on several threads.
bool lattice_synthesis_has_threads();

}  // namespace semiwave
