// Loop subdivision with OpenMesh's uniform subdivider (OpenMesh/Tools/Subdivider/Uniform/
// LoopT.hh), the same operator as `OpenMesh-commandlineSubdivider -l N`: the scaling
// benchmark's larger inputs (bunny00 split 1-to-4 once, twice, three times).
#pragma once

#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"

namespace semiwave::rd {

// `mesh` subdivided `steps` times (each step multiplies the faces by 4). Precondition: a
// manifold mesh (faces OpenMesh cannot add make kInvalidMesh). steps 0 returns the mesh.
Result<TriMesh> loop_subdivide(const TriMesh& mesh, int steps);

}  // namespace semiwave::rd
