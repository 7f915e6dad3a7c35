// Canonical semi-regular connectivity: the base mesh split 1-to-4 `levels` times, as a pure
// function of the base triangle list (the decoder rebuilds it from the Draco-decoded base).
// The exact vertex and triangle numbering is specified in spec/ALGORITHM-semiregular.md;
// summary:
//   * base edges are numbered like HalfedgeConnectivity: scanning halfedges h = 3f + k in
//     order, an edge gets the next index when first met; its "canonical direction" is that
//     of this first halfedge;
//   * level 0 = the base vertices; level j appends, in order, the vertices new at level j on
//     base edges (by edge index, then by position along the canonical direction), then those
//     inside base faces (by face, then row v, then u);
//   * in base face f, lattice point (i, k) of level j sits at (u, v) = (i, k) / 2^j; level j's
//     triangles are, per base face, per row k, per i: (i,k),(i+1,k),(i,k+1) then (unless the
//     last of the row) (i+1,k),(i+1,k+1),(i,k+1); oriented like the base face.
// Standard library only (decoder side).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "codec/common/domain_point.h"
#include "codec/common/halfedge.h"
#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"

namespace semiwave {

class SemiRegularHierarchy {
 public:
  // Fails (kInvalidMesh) unless base_triangles form an oriented 2-manifold (boundary allowed)
  // over base_vertex_count vertices, every vertex used; refuses (kLimitExceeded), before
  // allocating anything level-sized, when level `levels` would exceed max_faces (or 2^30)
  // faces; kInvalidArgument for levels < 0. Cost: linear in the finest level's size
  // (plus one hash-map pass over the base).
  static Result<SemiRegularHierarchy> build(uint32_t base_vertex_count,
                                            const std::vector<Triangle>& base_triangles, int levels,
                                            uint64_t max_faces = (1u << 26));

  int levels() const { return static_cast<int>(vertex_counts_.size()) - 1; }
  // V_j = V0 + E0 (2^j - 1) + F0 (2^j - 1)(2^j - 2) / 2; level j's vertices are the first
  // V_j of level j + 1.
  uint32_t vertex_count(int level) const { return vertex_counts_[level]; }
  uint32_t base_edge_count() const { return base_edge_count_; }
  uint32_t base_face_count() const { return static_cast<uint32_t>(triangles_[0].size()); }
  // F0 * 4^j triangles, ccw like the base.
  const std::vector<Triangle>& triangles(int level) const { return triangles_[level]; }
  // Vertices new at level j >= 1 (indices V_{j-1} .. V_j - 1), in that order: the two
  // level-(j-1) endpoints of the parent edge (for an edge vertex: in the base edge's
  // canonical direction). Empty for level 0.
  const std::vector<std::array<uint32_t, 2>>& parents(int level) const { return parents_[level]; }
  // Domain point of every vertex of the finest level, exact dyadic u, v (multiples of
  // 2^-levels): the first base face, in triangle order, that contains the vertex.
  const std::vector<DomainPoint>& domain_points() const { return domain_points_; }

 private:
  std::vector<uint32_t> vertex_counts_;
  uint32_t base_edge_count_ = 0;
  std::vector<std::vector<Triangle>> triangles_;
  std::vector<std::vector<std::array<uint32_t, 2>>> parents_;
  std::vector<DomainPoint> domain_points_;
};

// V_j and F_j of the formula above without building anything (64-bit, no overflow check
// beyond the caller's; used for limits).
uint64_t semi_regular_vertex_count(uint64_t v0, uint64_t e0, uint64_t f0, int level);

// Lattice points strictly inside one base face at `level`: (2^l - 1)(2^l - 2) / 2.
uint64_t semi_regular_interior_points(int level);

// What SemiRegularHierarchy::build and SemiRegularLayout::build refuse, in this order:
// kInvalidArgument for levels < 0, kInvalidMesh for an empty base, kLimitExceeded when level
// `levels` would exceed min(max_faces, 2^30) faces (on 64-bit counts, before anything
// level-sized exists), kInvalidMesh unless the base is an oriented 2-manifold in which every
// vertex is in a triangle. Returns the base's adjacency.
Result<HalfedgeConnectivity> check_semi_regular_base(uint32_t base_vertex_count,
                                                     const std::vector<Triangle>& base_triangles,
                                                     int levels, uint64_t max_faces);

}  // namespace semiwave
