// Mesh decimation for the simplify + Draco baselines: two well-kept edge-collapse simplifiers.
// Both collapse edges onto existing vertices (the result's positions are a subset of the
// input's), driven by quadric error metrics.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"

namespace semiwave::rd {

enum class Simplifier {
  kMeshoptimizer,    // meshopt_simplify (0.18), no error limit, borders free to move
  kOpenMeshQuadric,  // OpenMesh::Decimater::DecimaterT + ModQuadricT, no error limit
};

const char* simplifier_name(Simplifier s);  // "meshopt", "openmesh"

// Decimates `mesh` towards `target_vertices` vertices (the simplifiers stop early when no legal
// collapse remains, so the result may have more). Unreferenced vertices are dropped; the
// remaining ones are input vertices (meshopt: in input order; OpenMesh: in the order its garbage
// collection leaves). kInvalidArgument for target_vertices < 4,
// kInvalidMesh for an empty mesh. OpenMesh skips faces it cannot add (non-manifold ones).
Result<TriMesh> simplify(const TriMesh& mesh, size_t target_vertices, Simplifier simplifier);

// OpenMesh's quadric decimation of `mesh` down to exactly the vertices `keep` (indices into
// mesh.positions, locked; every other vertex is collapsed away as far as legal collapses go):
// the decimation's connectivity over given vertices, e.g. a base mesh's, so that a comparison
// with the base separates the choice of vertices from the choice of triangles. Errors as
// simplify, and kInvalidArgument for an index out of range or fewer than 4 distinct vertices.
Result<TriMesh> simplify_keeping(const TriMesh& mesh, const std::vector<uint32_t>& keep);

}  // namespace semiwave::rd
