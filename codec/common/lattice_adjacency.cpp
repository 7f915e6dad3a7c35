#include "codec/common/lattice_adjacency.h"

namespace semiwave {
namespace {

LatticeHalfedge make(uint32_t f, uint32_t i, uint32_t k, uint8_t down, uint8_t edge) {
  LatticeHalfedge h;
  h.face = f;
  h.i = i;
  h.k = k;
  h.down = down;
  h.edge = edge;
  return h;
}

}  // namespace

LatticeHalfedge LatticeAdjacency::leaving(uint32_t f, uint32_t i, uint32_t k, int d) const {
  switch (d) {
    case 0:
      return make(f, i, k, 0, 0);
    case 1:
      return make(f, i - 1, k, 1, 0);
    case 2:
      return make(f, i - 1, k, 0, 1);
    case 3:
      return make(f, i - 1, k - 1, 1, 1);
    case 4:
      return make(f, i, k - 1, 0, 2);
    default:
      return make(f, i, k - 1, 1, 2);
  }
}

void LatticeAdjacency::corner(const Halfedge& h, uint32_t c, uint32_t* i, uint32_t* k) const {
  static constexpr uint32_t kUp[3][2] = {{0, 0}, {1, 0}, {0, 1}};
  static constexpr uint32_t kDown[3][2] = {{1, 0}, {1, 1}, {0, 1}};
  const uint32_t(&o)[3][2] = h.down ? kDown : kUp;
  *i = h.i + o[c][0];
  *k = h.k + o[c][1];
}

uint32_t LatticeAdjacency::corner_vertex(const Halfedge& h, uint32_t c) const {
  uint32_t i, k;
  corner(h, c, &i, &k);
  return layout_.vertex(h.face, i, k, level_);
}

LatticeHalfedge LatticeAdjacency::up_on_side(uint32_t g, uint32_t s, uint32_t q) const {
  if (s == 0) return make(g, q, 0, 0, 0);
  if (s == 1) return make(g, n_ - 1 - q, q, 0, 1);
  return make(g, 0, n_ - 1 - q, 0, 2);
}

LatticeHalfedge LatticeAdjacency::across_side(uint32_t f, uint32_t s, uint32_t p) const {
  const uint32_t t = layout_.base_twin(3 * f + s);
  if (t == SemiRegularLayout::kNone) return Halfedge{};
  return up_on_side(t / 3, t % 3, n_ - 1 - p);
}

LatticeHalfedge LatticeAdjacency::twin(const Halfedge& h) const {
  const uint32_t f = h.face, i = h.i, k = h.k;
  if (h.down) {
    if (h.edge == 0) return make(f, i + 1, k, 0, 2);
    if (h.edge == 1) return make(f, i, k + 1, 0, 0);
    return make(f, i, k, 0, 1);
  }
  if (h.edge == 0) return k > 0 ? make(f, i, k - 1, 1, 1) : across_side(f, 0, i);
  if (h.edge == 1) return i + k + 1 < n_ ? make(f, i, k, 1, 2) : across_side(f, 1, k);
  return i > 0 ? make(f, i - 1, k, 1, 0) : across_side(f, 2, n_ - 1 - k);
}

bool LatticeAdjacency::is_boundary_from(const Halfedge& h) const {
  uint32_t i, k;
  corner(h, h.edge, &i, &k);
  const Triangle& t = layout_.base_triangle(h.face);
  if (i == 0 && k == 0) return layout_.is_base_boundary_vertex(t[0]);
  if (k == 0 && i == n_) return layout_.is_base_boundary_vertex(t[1]);
  if (i == 0 && k == n_) return layout_.is_base_boundary_vertex(t[2]);
  const uint32_t side = k == 0 ? 0 : (i + k == n_ ? 1 : (i == 0 ? 2 : 3));
  return side < 3 && layout_.base_twin(3 * h.face + side) == SemiRegularLayout::kNone;
}

uint32_t LatticeAdjacency::valence_from(const Halfedge& h) const {
  uint32_t i, k;
  corner(h, h.edge, &i, &k);
  const Triangle& t = layout_.base_triangle(h.face);
  if (i == 0 && k == 0) return layout_.base_valence(t[0]);
  if (k == 0 && i == n_) return layout_.base_valence(t[1]);
  if (i == 0 && k == n_) return layout_.base_valence(t[2]);
  return 6;  // a lattice point away from the base vertices is regular
}

LatticeHalfedge LatticeAdjacency::boundary_out_of_end(const Halfedge& h) const {
  Halfedge g = next(h);
  for (Halfedge t = twin(g); is_valid(t); t = twin(g)) g = next(t);
  return g;
}

}  // namespace semiwave
