// Halfedge adjacency over an indexed triangle list, for oriented 2-manifolds with
// or without boundary. Connectivity only: positions stay in TriMesh.
//
// Halfedge h = 3 * f + k runs from triangles[f][k] to triangles[f][(k + 1) % 3];
// next/prev stay inside the face, so only twins are stored. A boundary halfedge has
// no twin (kInvalid). Undirected edges are numbered in order of first appearance.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"

namespace semiwave {

class HalfedgeConnectivity {
 public:
  static constexpr uint32_t kInvalid = 0xffffffffu;

  // Builds adjacency for `triangles` over `vertex_count` vertices. Fails with
  // kInvalidMesh, naming the first offending element, when an edge has more than two
  // faces, two faces on an edge disagree in orientation, a vertex's faces do not form
  // a single fan (non-manifold vertex), or a triangle repeats a vertex.
  // Isolated vertices are allowed (they have no outgoing halfedge).
  static Result<HalfedgeConnectivity> build(size_t vertex_count,
                                            const std::vector<Triangle>& triangles);
  // The adjacency build() gives (same edge numbering, same outgoing halfedges) from twins
  // already known, without matching vertex pairs: for sub-meshes cut from a mesh whose
  // adjacency is at hand. Precondition: what build() would accept, with twins[h] its twin of
  // h (kInvalid on the boundary); nothing is checked.
  static HalfedgeConnectivity from_twins(size_t vertex_count,
                                         const std::vector<Triangle>& triangles,
                                         std::vector<uint32_t> twins);

  size_t vertex_count() const { return outgoing_.size(); }
  size_t face_count() const { return twin_.size() / 3; }
  size_t halfedge_count() const { return twin_.size(); }
  size_t edge_count() const { return edge_halfedge_.size(); }

  static uint32_t face(uint32_t h) { return h / 3; }
  static uint32_t next(uint32_t h) { return h - h % 3 + (h % 3 + 1) % 3; }
  static uint32_t prev(uint32_t h) { return h - h % 3 + (h % 3 + 2) % 3; }
  uint32_t twin(uint32_t h) const { return twin_[h]; }
  uint32_t from_vertex(uint32_t h) const { return (*triangles_)[h / 3][h % 3]; }
  uint32_t to_vertex(uint32_t h) const { return (*triangles_)[h / 3][(h % 3 + 1) % 3]; }
  bool is_boundary_halfedge(uint32_t h) const { return twin_[h] == kInvalid; }

  uint32_t edge(uint32_t h) const { return edge_of_[h]; }
  // A halfedge of edge e; for a boundary edge, its only halfedge.
  uint32_t edge_halfedge(uint32_t e) const { return edge_halfedge_[e]; }
  bool is_boundary_edge(uint32_t e) const { return twin_[edge_halfedge_[e]] == kInvalid; }

  // An outgoing halfedge of v; for a boundary vertex, the one whose edge is a boundary
  // edge with the face on its left, so that rotating counter-clockwise from it visits
  // every face around v. kInvalid for an isolated vertex.
  uint32_t outgoing(uint32_t v) const { return outgoing_[v]; }
  bool is_boundary_vertex(uint32_t v) const {
    return outgoing_[v] != kInvalid && twin_[outgoing_[v]] == kInvalid;
  }
  // The next outgoing halfedge counter-clockwise around from_vertex(h), kInvalid past
  // the last face of a boundary vertex.
  uint32_t rotate_ccw(uint32_t h) const { return twin_[prev(h)]; }

  // Neighbours of v in counter-clockwise order; for a boundary vertex the first and
  // last are its two boundary neighbours.
  std::vector<uint32_t> one_ring(uint32_t v) const;
  // Outgoing halfedges of v in counter-clockwise order (one per incident face).
  std::vector<uint32_t> outgoing_halfedges(uint32_t v) const;
  uint32_t valence(uint32_t v) const;

  // Boundary loops as vertex cycles, each following the boundary halfedges' direction.
  std::vector<std::vector<uint32_t>> boundary_loops() const;
  // Connected component of every face (by shared edges and vertices), and their count.
  std::vector<uint32_t> face_components(uint32_t* component_count) const;

 private:
  const std::vector<Triangle>* triangles_ = nullptr;  // borrowed: must outlive *this
  std::vector<uint32_t> twin_;
  std::vector<uint32_t> edge_of_;
  std::vector<uint32_t> edge_halfedge_;
  std::vector<uint32_t> outgoing_;

  // Edge numbers in order of first appearance and outgoing halfedges, from twin_.
  void index_edges_and_outgoing();
};

}  // namespace semiwave
