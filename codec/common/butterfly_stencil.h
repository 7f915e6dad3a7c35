// The butterfly prediction stencil (spec/ALGORITHM-wavelet.md, "Prediction") written once
// over any halfedge adjacency, so that the explicit per-level tables (wavelet.cpp, encoder
// and reference decoder) and the implicit lattice adjacency (lattice_adjacency.h, the fast
// decoder's fallback near base vertices and boundaries) emit the same terms in the same
// order. Every query is a property of the mesh (a halfedge from a to b is unique on an
// oriented 2-manifold), never of how halfedges are numbered.
//
// Adjacency A provides: a Halfedge type; is_valid(h), twin(h), next(h), prev(h),
// rotate_ccw(h) = twin(prev(h)), from_vertex(h), to_vertex(h); is_boundary_from(h) (is
// from_vertex(h) a boundary vertex), valence_from(h) (faces around an inner from_vertex(h));
// for a boundary halfedge h: boundary_out_of_start(h) (the boundary halfedge leaving
// from_vertex(h)) and boundary_out_of_end(h) (the one leaving to_vertex(h)).
// Out provides add(vertex, weight).
#pragma once

#include <cmath>
#include <cstdint>

namespace semiwave::butterfly {

inline constexpr double kPi = 3.14159265358979323846;

// s_j of the k >= 5 stencil, (1/4 + cos(2 pi j/k) + 1/2 cos(4 pi j/k)) / k, exactly as the
// spec computes it.
inline double irregular_weight_uncached(uint32_t k, uint32_t j) {
  const double x = 2.0 * kPi * j / k;
  return (0.25 + std::cos(x) + 0.5 * std::cos(2.0 * x)) / k;
}

// The same values from a table for k < 32 (the same expression, evaluated once per process:
// a decoder meets the same valences at every level).
inline double irregular_weight(uint32_t k, uint32_t j) {
  constexpr uint32_t kTable = 32;
  struct Table {
    double s[kTable][kTable] = {};
    Table() {
      for (uint32_t kk = 5; kk < kTable; ++kk)
        for (uint32_t jj = 0; jj < kk; ++jj) s[kk][jj] = irregular_weight_uncached(kk, jj);
    }
  };
  static const Table table;  // thread-safe initialization
  return k < kTable ? table.s[k][j] : irregular_weight_uncached(k, j);
}

template <class A>
uint32_t opposite(const A& c, typename A::Halfedge h) {
  return c.to_vertex(c.next(h));
}

// Zorin et al.'s stencil around inner vertex from_vertex(h) of valence k: 3/4 of the
// vertex, s_j of its ring starting at to_vertex(h); scaled by `scale` (1/2 when averaged).
template <class A, class Out>
void add_irregular(const A& c, typename A::Halfedge h, uint32_t k, double scale, Out* out) {
  out->add(c.from_vertex(h), 0.75 * scale);
  typename A::Halfedge g = h;
  for (uint32_t j = 0; j < k; ++j, g = c.rotate_ccw(g)) {
    double s;
    if (k == 3) {
      s = j == 0 ? 5.0 / 12.0 : -1.0 / 12.0;
    } else if (k == 4) {
      s = j == 0 ? 3.0 / 8.0 : (j == 2 ? -1.0 / 8.0 : 0.0);
    } else {
      s = irregular_weight(k, j);
    }
    if (s != 0.0) out->add(c.to_vertex(g), s * scale);
  }
}

// Butterfly wing: the vertex across the edge `g` of a wing triangle, or the parallelogram
// reflection (p + q - r: r is the wing's apex-opposite vertex) when g is on the boundary.
template <class A, class Out>
void add_wing(const A& c, typename A::Halfedge g, uint32_t reflect_from, double w, Out* out) {
  const typename A::Halfedge t = c.twin(g);
  if (c.is_valid(t)) {
    out->add(opposite(c, t), w);
  } else {
    out->add(c.from_vertex(g), w);
    out->add(c.to_vertex(g), w);
    out->add(reflect_from, -w);
  }
}

// The stencil of the new vertex on coarse halfedge h = a -> b.
template <class A, class Out>
void add_butterfly(const A& c, typename A::Halfedge h, Out* out) {
  const uint32_t a = c.from_vertex(h), b = c.to_vertex(h);
  const typename A::Halfedge t = c.twin(h);
  if (!c.is_valid(t)) {  // boundary: four-point rule along the boundary
    // Boundary halfedge a -> b (face on its left): the boundary continues at b and arrives
    // at a from the last vertex of a's ring.
    const uint32_t next_b = c.to_vertex(c.boundary_out_of_end(h));
    typename A::Halfedge g = c.boundary_out_of_start(h);
    while (c.is_valid(c.rotate_ccw(g))) g = c.rotate_ccw(g);
    const uint32_t prev_a = c.from_vertex(c.prev(g));
    out->add(a, 9.0 / 16.0);
    out->add(b, 9.0 / 16.0);
    out->add(prev_a, -1.0 / 16.0);
    out->add(next_b, -1.0 / 16.0);
    return;
  }
  const bool a_inner = !c.is_boundary_from(h), b_inner = !c.is_boundary_from(t);
  const uint32_t ka = a_inner ? c.valence_from(h) : 0;
  const uint32_t kb = b_inner ? c.valence_from(t) : 0;
  const bool a_irregular = a_inner && ka != 6, b_irregular = b_inner && kb != 6;
  if (a_irregular && b_irregular) {
    add_irregular(c, h, ka, 0.5, out);
    add_irregular(c, t, kb, 0.5, out);
    return;
  }
  if (a_irregular || (a_inner && !b_inner)) {
    add_irregular(c, h, ka, 1.0, out);
    return;
  }
  if (b_irregular || (b_inner && !a_inner)) {
    add_irregular(c, t, kb, 1.0, out);
    return;
  }
  // Regular 10-point stencil (both ends interior of valence 6, or both on the boundary).
  out->add(a, 0.5);
  out->add(b, 0.5);
  out->add(opposite(c, h), 0.125);
  out->add(opposite(c, t), 0.125);
  add_wing(c, c.next(h), a, -1.0 / 16.0, out);  // across (b, c)
  add_wing(c, c.prev(h), b, -1.0 / 16.0, out);  // across (c, a)
  add_wing(c, c.next(t), b, -1.0 / 16.0, out);  // across (a, d)
  add_wing(c, c.prev(t), a, -1.0 / 16.0, out);  // across (d, b)
}

}  // namespace semiwave::butterfly
