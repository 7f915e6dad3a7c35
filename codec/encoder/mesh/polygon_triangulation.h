// Splitting a planar-ish polygon into triangles (used by read_mesh).
#pragma once

#include <cstdint>
#include <vector>

#include "codec/common/tri_mesh.h"

namespace semiwave {

enum class PolygonSplit { kTriangle, kFan, kEarClipping, kFanFallback };

// Triangulates the polygon with corners `corners` (indices into `positions`, in order) and
// appends n - 2 triangles, oriented like the polygon, to `out`.
// Convex polygons (in the plane of their Newell normal) get a fan from the first corner;
// non-convex ones are ear-clipped; when clipping finds no ear (self-intersecting or
// degenerate polygon) the rest is fanned (kFanFallback). Precondition: corners.size() >= 3.
PolygonSplit triangulate_polygon(const std::vector<Vec3>& positions,
                                 const std::vector<uint32_t>& corners, std::vector<Triangle>* out);

}  // namespace semiwave
