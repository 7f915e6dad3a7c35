// OpenMesh's triangle mesh with a cheaper collapse test, for the quadric decimations (the
// tiling's first sites, the rd tools' simplify). Include as openmesh_mesh.h says.
#pragma once

#include <algorithm>
#include <vector>

#include "codec/encoder/mesh/openmesh_mesh.h"

namespace semiwave {

// is_collapse_ok gives TriConnectivity::is_collapse_ok's answer (OpenMesh 9: the edge and its
// ends not deleted, neither side's face with both other edges on the boundary, the far
// corners distinct, the ends sharing no neighbour but those corners, an edge between boundary
// vertices on the boundary), but compares the ends' one-rings through a small array instead of
// writing status tags over both rings with the library's circulators: that test was most of
// the decimation's time. decimate_quadric<DecimationMesh> calls it through the mesh type, so the
// collapses, hence the survivors, are those of OpenMesh's own test (tested on real meshes).
class DecimationMesh : public OMesh {
 public:
  bool is_collapse_ok(HalfedgeHandle v0v1) {
    if (status(edge_handle(v0v1)).deleted()) return false;
    const HalfedgeHandle v1v0 = opposite_halfedge_handle(v0v1);
    const VertexHandle v0 = to_vertex_handle(v1v0), v1 = to_vertex_handle(v0v1);
    if (status(v0).deleted() || status(v1).deleted()) return false;
    // The far corners of the faces on either side (invalid on a boundary side).
    VertexHandle vl, vr;
    for (const HalfedgeHandle side : {v0v1, v1v0}) {
      if (is_boundary(side)) continue;
      const HalfedgeHandle h1 = next_halfedge_handle(side), h2 = next_halfedge_handle(h1);
      (side == v0v1 ? vl : vr) = to_vertex_handle(h1);
      if (is_boundary(opposite_halfedge_handle(h1)) && is_boundary(opposite_halfedge_handle(h2))) {
        return false;
      }
    }
    if (vl == vr) return false;
    // The link condition: no common neighbour but vl and vr.
    ring_.clear();
    const HalfedgeHandle first = halfedge_handle(v1);
    HalfedgeHandle h = first;
    do {
      ring_.push_back(to_vertex_handle(h).idx());
      h = next_halfedge_handle(opposite_halfedge_handle(h));
    } while (h != first);
    const HalfedgeHandle start = halfedge_handle(v0);
    h = start;
    do {
      const VertexHandle w = to_vertex_handle(h);
      if (w != vl && w != vr && std::find(ring_.begin(), ring_.end(), w.idx()) != ring_.end()) {
        return false;
      }
      h = next_halfedge_handle(opposite_halfedge_handle(h));
    } while (h != start);
    return !(is_boundary(v0) && is_boundary(v1) && !is_boundary(v0v1) && !is_boundary(v1v0));
  }

 private:
  std::vector<int> ring_;
};

}  // namespace semiwave
