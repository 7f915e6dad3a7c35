// Topological invariants of a triangle mesh: component count, boundary-loop count, genus.
// Used to verify that a base triangulation has the topology of the surface it stands for.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/common/halfedge.h"
#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"

namespace semiwave {

struct SurfaceTopology {
  uint32_t components = 0;  // face components (vertices not in any face are ignored)
  uint32_t boundary_loops = 0;
  int64_t euler = 0;  // V - E + F over referenced vertices
  int64_t genus = 0;  // sum over components of (2 - loops_c - euler_c) / 2
  // Per component (numbered as HalfedgeConnectivity::face_components does).
  std::vector<int64_t> component_euler;
  std::vector<uint32_t> component_loops;
};

// Fails with kInvalidMesh when `triangles` is not an oriented 2-manifold (the reasons of
// HalfedgeConnectivity::build).
Result<SurfaceTopology> surface_topology(size_t vertex_count,
                                         const std::vector<Triangle>& triangles);

// The same from an adjacency already built.
SurfaceTopology surface_topology(const HalfedgeConnectivity& adjacency,
                                 const std::vector<Triangle>& triangles);

}  // namespace semiwave
