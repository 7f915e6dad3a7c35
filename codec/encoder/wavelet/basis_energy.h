// How much a coefficient of each level moves the finest level: the weights the format 2.0
// writer orders its bit-plane units by (distortion decrease = weight * squared coefficient
// error). Measured on the stream's own reconstruction, so frames, stencils and boundaries
// are those of the mesh.
#pragma once

#include <vector>

#include "codec/common/quantization.h"
#include "codec/common/semi_regular.h"
#include "codec/common/status.h"
#include "codec/common/wavelet.h"

namespace semiwave::wavelet {

// weights[j] (j = 1..J; [0] = 1): the mean, over level j's new vertices, of the squared
// finest-level displacement (summed over the V_J vertices) caused by a change d of one
// coefficient, divided by d^2. Measured by one synthesis of levels j..J per level with every
// level-j normal coefficient moved by +-d (random signs, d = the level's normal step), the
// other levels' integers unchanged: a linearization around the reconstruction. Cost: J(J+1)/2
// level syntheses. levels and reconstruction as encode_closed_loop returns them.
Result<std::vector<double>> level_basis_energy(
    const SemiRegularHierarchy& hierarchy, WaveletTransform transform, WaveletUpdate update,
    const std::vector<QuantizedLevel>& levels,
    const std::vector<std::vector<Vec3>>& reconstruction);

// distortion[j][k] (j = 1..J; [0] empty unless coarse_base is given), k = 0 .. top_j + 1
// with top_j level j's highest
// bit-plane (FORMAT-2.md 3.1): the squared finest-level error (summed over the V_J vertices,
// against reconstruction[J]) when level j's coefficients hold only their planes down to k
// (format::plane_reconstruction; k = top_j + 1: all 0) and every other level is complete.
// Not a linearization: the frames that level j's error tilts are in it. distortion[j][0] is 0;
// an all-zero level gets {0}. One synthesis of levels j..J per (j, k), on `threads` threads
// (0: all cores; the result does not depend on it). With coarse_base non-empty (format 2.0's
// base units), levels[0] holds the base refinement's integers (x, y, z; steps.normal the base
// step) over those coordinates and distortion[0] is measured the same way: the base at
// coarse_base + its planes down to k, levels 1..J complete.
Result<std::vector<std::vector<double>>> level_plane_distortion(
    const SemiRegularHierarchy& hierarchy, WaveletTransform transform, WaveletUpdate update,
    const std::vector<QuantizedLevel>& levels, const std::vector<std::vector<Vec3>>& reconstruction,
    int threads, const std::vector<Vec3>& coarse_base = {});

}  // namespace semiwave::wavelet
