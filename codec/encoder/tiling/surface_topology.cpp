#include "codec/encoder/tiling/surface_topology.h"

#include "codec/common/halfedge.h"

namespace semiwave {

SurfaceTopology surface_topology(const HalfedgeConnectivity& adjacency,
                                 const std::vector<Triangle>& triangles) {
  SurfaceTopology topo;
  const std::vector<uint32_t> face_component = adjacency.face_components(&topo.components);
  topo.component_euler.assign(topo.components, 0);
  topo.component_loops.assign(topo.components, 0);

  std::vector<uint32_t> vertex_component(adjacency.vertex_count(), HalfedgeConnectivity::kInvalid);
  for (uint32_t f = 0; f < triangles.size(); ++f) {
    const uint32_t c = face_component[f];
    topo.component_euler[c] += 1;  // F
    for (uint32_t v : triangles[f]) {
      if (vertex_component[v] == HalfedgeConnectivity::kInvalid) {
        vertex_component[v] = c;
        topo.component_euler[c] += 1;  // V
      }
    }
  }
  for (uint32_t e = 0; e < adjacency.edge_count(); ++e) {
    topo.component_euler[face_component[HalfedgeConnectivity::face(adjacency.edge_halfedge(e))]] -=
        1;
  }
  const std::vector<std::vector<uint32_t>> loops = adjacency.boundary_loops();
  topo.boundary_loops = static_cast<uint32_t>(loops.size());
  for (const auto& loop : loops) topo.component_loops[vertex_component[loop.front()]] += 1;
  for (uint32_t c = 0; c < topo.components; ++c) {
    topo.euler += topo.component_euler[c];
    topo.genus += (2 - int64_t{topo.component_loops[c]} - topo.component_euler[c]) / 2;
  }
  return topo;
}

Result<SurfaceTopology> surface_topology(size_t vertex_count,
                                         const std::vector<Triangle>& triangles) {
  Result<HalfedgeConnectivity> adjacency = HalfedgeConnectivity::build(vertex_count, triangles);
  if (!adjacency.is_ok()) return adjacency.status();
  return surface_topology(adjacency.value(), triangles);
}

}  // namespace semiwave
