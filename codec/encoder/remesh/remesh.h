// Semi-regular remeshing: every vertex of the canonical semi-regular hierarchy placed on the
// input surface through the base-domain parameterization (issue: subdivision connectivity by
// geometrically uniform sampling).
//
// Sampling rules, level by level (a level-j vertex is the midpoint of its parent edge (a, b)):
//   * parametric: at the midpoint of a and b in the parameter plane of the base face's chart,
//     i.e. at the dyadic barycentric points of each base face;
//   * geometric (Eck et al. 1995; the seed paper's Figure 4): each level-(j-1) triangle's region
//     re-parameterized on its own with its sides spaced by surface arclength, and split at that
//     map's midpoints (geometric_sampling.h), so samples spread evenly on the surface instead of
//     following the distortion of the base face's chart.
// The seed's mix: the first `geometric_levels` levels geometric, then parametric up to J
// (its Figure 4 (e) and (f): 3 + 1 and 3 + 2). Each vertex is computed once, so vertices on
// shared base edges and base vertices are shared: the remesh is watertight where the input is
// closed and keeps its boundaries (base boundary edges run along the input boundary).
#pragma once

#include <vector>

#include "codec/common/domain_point.h"
#include "codec/common/semi_regular.h"
#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"
#include "codec/encoder/base_domain/base_domain.h"
#include "codec/encoder/base_domain/surface_locator.h"
#include "codec/encoder/parallel/parallel_for.h"
#include "codec/encoder/remesh/base_correspondence.h"

namespace semiwave {

// Where the vertices of the levels after the geometric ones go.
enum class RemeshPlacement {
  kParametric,  // at the dyadic points of the base charts (of the level-G regions' maps)
  kNormal,      // inside base faces: normal-mesh piercing, the parametric midpoint as
                // fallback (normal_placement.h); on base edges: as kParametric
};

struct RemeshOptions {
  int geometric_levels = 0;  // levels 1..G geometric, then `placement`
  RemeshPlacement placement = RemeshPlacement::kParametric;
  double normal_reach = 1.0;  // kNormal: farthest piercing taken, in parent-edge lengths
  // Geometric levels: each region's map (and each base chart, before its first split) relaxed
  // towards least L2 stretch by this many re-weighted solves (geometric_sampling.h). Where a
  // convex-combination map collapses a horn or a limb, parametric and geometric samples miss
  // it (G = 5 does not help); 20 brings camel's J = 5 remesh from 70.0 to 84.5 dB.
  int stretch_iterations = 0;
  // Only maps whose scale-free L2 stretch exceeds this are relaxed (geometric_sampling.h).
  double stretch_threshold = 0.0;
  // Threads for the geometric levels (their result does not depend on the count) and progress.
  parallel::Options parallel;
};

struct Remesh {
  std::vector<Vec3> positions;        // finest level, hierarchy order (level j = prefix V_j)
  std::vector<double> level_seconds;  // per level 0..J
  size_t subcharts = 0;               // geometric levels: regions re-parameterized on their own
  size_t affine_fallbacks = 0;        // ... of which kept the parent's map (own map flipped)
  size_t normal_pierced = 0;          // kNormal: vertices at a piercing
  size_t normal_missed = 0;           // ... at the parametric midpoint, no piercing in reach
  size_t normal_flip_reverted = 0;    // ... pierced, moved back by the chart flip check
};

// Samples every vertex of `hierarchy` on the surface of `domain`.
// Preconditions: `hierarchy` was built on a base mesh whose face f stands for domain face
// face_map.domain_face[f] (identity_face_map when built on domain.base itself; see
// match_base_meshes for a Draco-decoded base). Level 0 vertices are placed at the sites.
Result<Remesh> remesh(const BaseDomain& domain, const SurfaceLocator& locator,
                      const SemiRegularHierarchy& hierarchy, const BaseFaceMap& face_map,
                      const RemeshOptions& options);

// Level j of a remesh as a mesh (the first V_j positions and level j's triangles).
TriMesh remesh_level(const Remesh& remesh, const SemiRegularHierarchy& hierarchy, int level);

}  // namespace semiwave
