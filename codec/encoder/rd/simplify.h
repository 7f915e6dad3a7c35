// Mesh decimation for the simplify + Draco baselines: two well-kept edge-collapse simplifiers.
// Both collapse edges onto existing vertices (the result's positions are a subset of the
// input's), driven by quadric error metrics.
#pragma once

#include <cstddef>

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
// remaining ones keep their input order. kInvalidArgument for target_vertices < 4,
// kInvalidMesh for an empty mesh. OpenMesh skips faces it cannot add (non-manifold ones).
Result<TriMesh> simplify(const TriMesh& mesh, size_t target_vertices, Simplifier simplifier);

}  // namespace semiwave::rd
