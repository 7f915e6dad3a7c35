// The one-rings of the inner base vertices at one level, gathered once per level over the
// implicit halfedges (lattice_adjacency.h), so that the irregular butterfly stencils at the
// base vertices (butterfly::add_irregular: the vertex and its ring in rotate_ccw order) do
// not walk around the vertex again for each of its edges. Standard library only.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/common/semi_regular_layout.h"

namespace semiwave {

class CornerRings {
 public:
  // The rings of level `level`'s inner base vertices.
  CornerRings(const SemiRegularLayout& layout, int level);

  // A halfedge from base vertex `center` to the ring's entry `at`: the interface
  // butterfly::add_irregular reads (from_vertex, to_vertex, rotate_ccw).
  struct Halfedge {
    uint32_t center = 0, at = 0;
  };
  // The halfedge from inner base vertex v to `neighbour`; precondition: neighbour is on v's
  // ring at this level.
  Halfedge leaving(uint32_t v, uint32_t neighbour) const;
  bool has_ring(uint32_t v) const { return start_[v] != start_[v + 1]; }

  uint32_t from_vertex(const Halfedge& h) const { return h.center; }
  uint32_t to_vertex(const Halfedge& h) const { return ring_[start_[h.center] + h.at]; }
  Halfedge rotate_ccw(const Halfedge& h) const {
    const uint32_t k = start_[h.center + 1] - start_[h.center];
    return {h.center, h.at + 1 == k ? 0 : h.at + 1};
  }

 private:
  std::vector<uint32_t> start_;  // ring of v: ring_[start_[v], start_[v + 1]) (empty: boundary)
  std::vector<uint32_t> ring_;
};

}  // namespace semiwave
