// Halfedge adjacency of one semi-regular level computed from lattice coordinates, with
// nothing stored per level: the interface butterfly_stencil.h expects. A halfedge is a
// lattice triangle of base face f at level l, "up" [(i,k), (i+1,k), (i,k+1)] or "down"
// [(i+1,k), (i+1,k+1), (i,k+1)] (spec/ALGORITHM-semiregular.md, "Triangles"), and the
// corner it leaves; crossing a base edge goes through the base twin. Cheap per query, so
// the decoder uses it only where the flat lattice rule does not apply (edges at a base
// vertex or on the boundary).
#pragma once

#include <cstdint>

#include "codec/common/semi_regular_layout.h"

namespace semiwave {

struct LatticeHalfedge {
  uint32_t face = SemiRegularLayout::kNone;  // kNone: no halfedge (across the boundary)
  uint32_t i = 0, k = 0;
  uint8_t down = 0;  // 0: up triangle, 1: down triangle
  uint8_t edge = 0;  // from corner `edge` to corner `edge + 1` (mod 3)
};

class LatticeAdjacency {
 public:
  using Halfedge = LatticeHalfedge;

  LatticeAdjacency(const SemiRegularLayout& layout, int level)
      : layout_(layout), level_(level), n_(1u << level) {}

  // The halfedge from lattice point (i, k) of face f in direction d (0..5: (1,0), (0,1),
  // (-1,1), (-1,0), (0,-1), (1,-1)), with its triangle on the left inside face f.
  // Precondition: that triangle is in face f's lattice.
  Halfedge leaving(uint32_t f, uint32_t i, uint32_t k, int d) const;

  static bool is_valid(const Halfedge& h) { return h.face != SemiRegularLayout::kNone; }
  static Halfedge next(Halfedge h) {
    h.edge = static_cast<uint8_t>(h.edge == 2 ? 0 : h.edge + 1);
    return h;
  }
  static Halfedge prev(Halfedge h) {
    h.edge = static_cast<uint8_t>(h.edge == 0 ? 2 : h.edge - 1);
    return h;
  }
  Halfedge twin(const Halfedge& h) const;
  Halfedge rotate_ccw(const Halfedge& h) const { return twin(prev(h)); }
  uint32_t from_vertex(const Halfedge& h) const { return corner_vertex(h, h.edge); }
  uint32_t to_vertex(const Halfedge& h) const { return corner_vertex(h, (h.edge + 1) % 3); }
  bool is_boundary_from(const Halfedge& h) const;
  uint32_t valence_from(const Halfedge& h) const;
  Halfedge boundary_out_of_start(const Halfedge& h) const { return h; }
  Halfedge boundary_out_of_end(const Halfedge& h) const;

 private:
  void corner(const Halfedge& h, uint32_t c, uint32_t* i, uint32_t* k) const;
  uint32_t corner_vertex(const Halfedge& h, uint32_t c) const;
  // The up triangle of face g whose edge s lies on g's side s at parameter q (its edge
  // from q to q + 1 along base halfedge 3g + s).
  Halfedge up_on_side(uint32_t g, uint32_t s, uint32_t q) const;
  // Across side s of face f at parameter p, or no halfedge on the boundary.
  Halfedge across_side(uint32_t f, uint32_t s, uint32_t p) const;

  const SemiRegularLayout& layout_;
  int level_;
  uint32_t n_;
};

}  // namespace semiwave
