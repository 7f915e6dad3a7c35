// Shared by the tiling tests: one default tiling per real mesh (read with read_mesh), computed
// once per test run.
#pragma once

#include <string>

#include "codec/common/halfedge.h"
#include "codec/common/tri_mesh.h"
#include "codec/encoder/tiling/voronoi_tiling.h"

namespace semiwave::test {

struct TiledMesh {
  std::string name;
  TriMesh mesh;
  HalfedgeConnectivity adjacency;
  Tiling tiling;
  double seconds = 0;      // build_voronoi_tiling wall time
  double cpu_seconds = 0;  // and process CPU time (the machine may be shared)
};

// real_mesh(name) tiled with default options (cached: the same object on every call).
const TiledMesh& tiled_real_mesh(const std::string& name);

}  // namespace semiwave::test
