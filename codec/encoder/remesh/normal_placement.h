// Normal-mesh placement (Guskov, Vidimce, Sweldens, Schroeder, "Normal meshes", SIGGRAPH 2000)
// for the parametric levels of a remesh: a new vertex inside a base face is where the line
// through its predicted point (the midpoint of its parent edge) along the predicted normal (the
// sum of the area-weighted normals of the parent edge's two triangles) pierces the surface.
// The piercing is taken only if it lies within `max_distance_ratio` parent-edge lengths of the
// predicted point and inside the parameter region of the parent edge's two triangles (in the
// base face's chart); of several such piercings the nearest. Otherwise the vertex goes to the
// parametric midpoint of its parents (the midpoint of their chart positions). A level is then
// checked: wherever one of its triangles has a pierced corner and is flipped (or degenerate) in
// the chart, or faces away from a pierced corner's predicted normal on the surface, or is folded
// by more than 90 degrees onto a neighbour, its pierced corners fall back, until no such
// triangle is left; so the remesh of every base face stays an embedding of its chart.
// Vertices on base edges keep the position the caller gave them (on the base edge's curve).
#pragma once

#include <cstddef>
#include <vector>

#include "codec/common/semi_regular.h"
#include "codec/common/status.h"
#include "codec/encoder/base_domain/base_domain.h"
#include "codec/encoder/remesh/base_correspondence.h"

namespace semiwave {

struct NormalPlacementStats {
  size_t pierced = 0;        // vertices placed at a piercing (and kept there)
  size_t missed = 0;         // no piercing inside the region within reach: parametric midpoint
  size_t flip_reverted = 0;  // pierced, then moved back to the midpoint by the flip check
};

// Re-places the vertices inside base faces of levels first_level..J (first_level >= 1) of
// `positions` (every vertex of the finest level, as remesh() computes them; levels below
// first_level and base-edge vertices are read, not changed). Adds each level's time to
// (*level_seconds)[level]. Deterministic; level j depends on levels < j only (prefix property).
// Errors: kInvalidArgument for first_level < 1 or max_distance_ratio <= 0.
Status place_normal(const BaseDomain& domain, const SemiRegularHierarchy& hierarchy,
                    const BaseFaceMap& face_map, int first_level, double max_distance_ratio,
                    std::vector<Vec3>* positions, std::vector<double>* level_seconds,
                    NormalPlacementStats* stats);

}  // namespace semiwave
