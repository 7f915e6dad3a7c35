// A preprocessing step for build_voronoi_tiling: boundary loops joined by an interior edge (a
// hole one edge away from another hole or the outer border, common in scans) cannot be tiled,
// because the tile holding that edge would touch both loops. Splitting such edges at their
// midpoints puts an interior vertex between the loops without changing the surface.
// repair_mesh (mesh_repair.h) runs it last, so every mesh the encoder reads has been through it.
#pragma once

#include <cstddef>

#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"

namespace semiwave {

// Splits at its midpoint every interior edge whose two ends lie on different boundary loops,
// repeating until none is left. Vertices and faces keep their indices: a split face keeps one
// half and the other half is appended, and the midpoints are appended as new vertices.
// `split_edges` (optional) receives the number of edges split (0: the mesh comes back as is).
// Necessary, not always sufficient: where the gap between two loops is then a single midpoint,
// the tiling can still fail (kLimitExceeded) and needs a finer mesh there (a 60x60 grid with
// 40 one-triangle holes, two of them next to the border, still fails; a single hole next to the
// border and 150 holes on a 100x100 grid pass).
// Fails with kInvalidMesh when the mesh is not an oriented 2-manifold.
Result<TriMesh> separate_boundary_loops(const TriMesh& mesh, size_t* split_edges = nullptr);

}  // namespace semiwave
