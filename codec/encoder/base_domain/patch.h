// A disc sub-mesh of the cut mesh (a tile, a base face's region, or the two regions of a base
// edge) with local indices, and its parameterization onto a convex polygon whose corners are
// given vertices.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/common/status.h"
#include "codec/common/vec3.h"
#include "codec/encoder/base_domain/cut_mesh.h"
#include "codec/encoder/base_domain/segment_insertion.h"
#include "codec/encoder/param/parameterize.h"

namespace semiwave::base_domain {

struct Patch {
  std::vector<uint32_t> faces;      // cut-mesh faces
  std::vector<uint32_t> vertices;   // local -> cut-mesh vertex
  std::vector<Vec3> positions;      // local
  std::vector<Triangle> triangles;  // local, same order as faces
  std::vector<uint32_t> loop;       // the boundary loop (local indices, ccw)
  std::vector<uint32_t> twins;      // per local halfedge (3 face + k), kNone on the boundary
};

// The faces of `set` reachable from `seeds` through edges that are not curves (other than
// `crossable`) and not boundary. kNone seeds are ignored.
std::vector<uint32_t> collect_faces(const CutMesh& mesh, const FaceSet& set,
                                    const std::vector<uint32_t>& seeds, uint32_t crossable = kNone);

// Builds the patch of `faces`; fails (kInternal, naming `what`) unless it is a disc.
Result<Patch> make_patch(const CutMesh& mesh, std::vector<uint32_t> faces, const char* what);

// Splits every edge inside the patch (both its faces in the patch) whose two ends lie on the same
// side of the polygon (corners belong to both of their sides): such an edge would be mapped onto
// the side and squash its triangles (Floater's "dividing edge"). `corners` are cut-mesh vertices
// in loop order. Returns the number of splits; the patch must be rebuilt when it is not 0.
size_t split_dividing_edges(CutMesh& mesh, const Patch& patch,
                            const std::vector<uint32_t>& corner_vertices);
// The halfedges split_dividing_edges would split (none: the patch can be mapped as it is).
std::vector<uint32_t> dividing_edges(const CutMesh& mesh, const Patch& patch,
                                     const std::vector<uint32_t>& corner_vertices);

struct PatchMapOptions {
  param::Weights weights = param::Weights::kShapePreserving;
};

// Maps the patch onto `polygon` (convex, ccw) with corners[i] (cut-mesh vertex) pinned to
// polygon[i], or onto the unit circle when `polygon` is empty. Requires the corners in the loop's
// cyclic order. If the map flips or flattens a triangle, re-solves with the direct solver, then
// with mean-value weights (counted in *fallbacks); fails if it still does. `patch` comes from
// make_patch (kInvalidArgument otherwise: it needs the patch's twins).
Result<std::vector<Vec2>> map_patch(const Patch& patch, const std::vector<uint32_t>& corners,
                                    const std::vector<Vec2>& polygon,
                                    const PatchMapOptions& options, size_t* fallbacks);

// Positions of corner vertices (cut-mesh indices) in patch.loop, rotated to start at corners[0];
// empty unless each occurs exactly once and in the given cyclic order.
std::vector<size_t> corner_positions(const Patch& patch, const std::vector<uint32_t>& corners);

}  // namespace semiwave::base_domain
