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

}  // namespace semiwave::wavelet
