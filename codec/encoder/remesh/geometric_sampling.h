// Geometrically uniform sampling (Eck et al. 1995, section on remeshing; the seed paper's
// Figure 4): level by level, each triangle's region of the surface is re-parameterized on its
// own onto a triangle whose sides are spaced by surface arclength, and split 1-to-4 at the
// midpoints of that parameterization. Its edge midpoints are the arclength midpoints of the
// edge curves, and its inner edges follow the region's own map rather than the distortion of
// the base face's chart, so samples spread evenly over the surface.
#pragma once

#include <cstddef>

#include "codec/common/semi_regular.h"
#include "codec/common/status.h"
#include "codec/encoder/base_domain/base_domain.h"
#include "codec/encoder/parallel/parallel_for.h"
#include "codec/encoder/remesh/base_correspondence.h"

namespace semiwave {

struct GeometricSamplingStats {
  size_t subcharts = 0;         // region maps computed (all geometric levels)
  size_t affine_fallbacks = 0;  // regions whose own map failed or flipped: kept affine instead
};

// Stretch relaxation of the geometric levels' maps (Yoshizawa et al. 2004).
struct StretchRelaxation {
  int iterations = 0;  // re-weighted solves, the best kept (0: none)
  // Only maps whose scale-free L2 stretch (Sander's, over that of the similarity with the same
  // areas: 1 for a map that only scales) exceeds this are relaxed.
  double threshold = 0.0;
};

// Positions of every vertex of `hierarchy`: levels 1..G by geometric splitting, levels G+1..J
// parametrically inside the level-G regions' maps (G = min(geometric_levels, J)). Level 0
// vertices are the corners of the charts. `positions` is resized to the finest level.
// relaxation.iterations > 0: each base chart (boundary fixed) and each region's own map whose
// scale-free L2 stretch exceeds relaxation.threshold is then relaxed towards least L2 stretch
// (Yoshizawa et al. 2004, that many re-weighted solves, the best kept), so parts of the surface a
// convex-combination map collapses (horns, ears, limbs inside a region) get their share of the
// samples. Base charts, the regions of each level and the parametric samples run on
// options.threads threads; the result does not depend on the count (each vertex is placed by the
// first cell in cell order that holds it, as with one thread). Preconditions: as remesh() (face_map
// relates the hierarchy's base faces to domain faces, with the same orientation). Errors: kInternal
// if a level's vertex is not reached.
Status sample_geometric(const BaseDomain& domain, const SemiRegularHierarchy& hierarchy,
                        const BaseFaceMap& face_map, int geometric_levels,
                        std::vector<Vec3>* positions, std::vector<double>* level_seconds,
                        GeometricSamplingStats* stats, const StretchRelaxation& relaxation = {},
                        const parallel::Options& options = {});

}  // namespace semiwave
