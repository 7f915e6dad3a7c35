#include "codec/common/lattice_corner_rings.h"

#include "codec/common/lattice_adjacency.h"

namespace semiwave {

CornerRings::CornerRings(const SemiRegularLayout& layout, int level) {
  const uint32_t vertices = layout.base_vertex_count();
  const uint32_t n = 1u << level;
  // A halfedge leaving each base vertex: along side s of a face holding it at corner s.
  std::vector<LatticeHalfedge> first(vertices);
  std::vector<uint8_t> seen(vertices, 0);
  const LatticeAdjacency adjacency(layout, level);
  const uint32_t corner[3][2] = {{0, 0}, {n, 0}, {0, n}};
  for (uint32_t f = 0; f < layout.base_face_count(); ++f) {
    for (uint32_t s = 0; s < 3; ++s) {
      const uint32_t v = layout.base_triangle(f)[s];
      if (seen[v]) continue;
      seen[v] = 1;
      first[v] = adjacency.leaving(f, corner[s][0], corner[s][1], static_cast<int>(2 * s));
    }
  }
  start_.assign(vertices + 1, 0);
  for (uint32_t v = 0; v < vertices; ++v) {
    const bool inner = !layout.is_base_boundary_vertex(v);
    start_[v + 1] = start_[v] + (inner ? layout.base_valence(v) : 0);
  }
  ring_.resize(start_[vertices]);
  for (uint32_t v = 0; v < vertices; ++v) {
    LatticeHalfedge h = first[v];
    for (uint32_t j = start_[v]; j < start_[v + 1]; ++j, h = adjacency.rotate_ccw(h)) {
      ring_[j] = adjacency.to_vertex(h);
    }
  }
}

CornerRings::Halfedge CornerRings::leaving(uint32_t v, uint32_t neighbour) const {
  uint32_t at = 0;
  while (start_[v] + at + 1 < start_[v + 1] && ring_[start_[v] + at] != neighbour) ++at;
  return {v, at};
}

}  // namespace semiwave
