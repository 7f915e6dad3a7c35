// The canonical semi-regular connectivity (spec/ALGORITHM-semiregular.md) as functions of the
// base mesh, with nothing level-sized stored: vertex indices of lattice points, the
// triangle list of a level written straight into a caller's buffer, and the base facts the
// implicit stencils need (twins, canonical halfedges, valences). SemiRegularHierarchy keeps
// the same numbering as explicit per-level lists for the encoder; the decoder uses this.
// Standard library only (decoder side).
#pragma once

#include <cstdint>
#include <vector>

#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"

namespace semiwave {

class SemiRegularLayout {
 public:
  static constexpr uint32_t kNone = 0xffffffffu;

  // Same validation and messages as SemiRegularHierarchy::build: kInvalidArgument for
  // levels < 0, kLimitExceeded (before anything else is allocated) when level `levels`
  // exceeds max_faces (or 2^30) faces, kInvalidMesh unless the base is an oriented
  // 2-manifold over base_vertex_count vertices, every vertex used. Cost: the base only.
  static Result<SemiRegularLayout> build(uint32_t base_vertex_count,
                                         const std::vector<Triangle>& base_triangles, int levels,
                                         uint64_t max_faces = (1u << 26));

  int levels() const { return static_cast<int>(vertex_counts_.size()) - 1; }
  uint32_t vertex_count(int level) const { return vertex_counts_[level]; }
  uint64_t face_count(int level) const { return uint64_t{base_face_count()} << (2 * level); }
  uint32_t base_vertex_count() const { return vertex_counts_[0]; }
  uint32_t base_face_count() const { return static_cast<uint32_t>(base_.size()); }
  uint32_t base_edge_count() const { return edge_count_; }
  const Triangle& base_triangle(uint32_t f) const { return base_[f]; }
  const std::vector<Triangle>& base_triangles() const { return base_; }

  // Base halfedge h = 3f + s: its twin (kNone on the boundary), its edge, and whether it is
  // the edge's canonical (first met) halfedge.
  uint32_t base_twin(uint32_t h) const { return twin_[h]; }
  uint32_t base_edge(uint32_t h) const { return edge_of_[h]; }
  bool is_canonical(uint32_t h) const { return canonical_[h] != 0; }
  // Faces around base vertex v, and whether v is on the boundary.
  uint32_t base_valence(uint32_t v) const { return valence_[v]; }
  bool is_base_boundary_vertex(uint32_t v) const { return boundary_vertex_[v] != 0; }

  // Global index of lattice point (i, k), i + k <= 2^level, of base face f.
  uint32_t vertex(uint32_t f, uint32_t i, uint32_t k, int level) const;
  // Index of the point at s / 2^level along base halfedge h (0 < s < 2^level).
  uint32_t edge_vertex(uint32_t h, uint32_t s, int level) const;
  // Index of the first vertex new at `level` inside base face f (its row-major order
  // follows).
  uint32_t first_interior_vertex(int level, uint32_t f) const;
  // vertex(f, i, k, level) for a point inside the face (i, k > 0, i + k < 2^level) that is
  // new at `level` (i or k odd), without vertex()'s tests.
  uint32_t new_interior_vertex(uint32_t f, uint32_t i, uint32_t k, int level) const {
    return first_interior_vertex(level, f) + row_start_[level][k] +
           ((k % 2 == 1) ? i - 1 : (i - 1) / 2);
  }

  // Lattice points of face f at `level`, row k at offset k (n + 1) - k (k - 1) / 2 (n =
  // 2^level), into grid[0, (n + 1)(n + 2) / 2).
  void face_lattice(uint32_t f, int level, uint32_t* grid) const;
  // Level `level`'s triangle list, 3 indices per triangle, F0 * 4^level triangles, into
  // out (the spec's order). Linear time, writes each index once.
  void write_triangles(int level, uint32_t* out) const;
  // Only base faces [first_face, last_face): their triangles start at out.
  void write_triangles(int level, uint32_t first_face, uint32_t last_face, uint32_t* out) const;

 private:
  std::vector<Triangle> base_;
  std::vector<uint32_t> vertex_counts_;
  uint32_t edge_count_ = 0;
  std::vector<uint32_t> twin_, edge_of_, valence_;
  std::vector<uint8_t> canonical_, boundary_vertex_;
  // Per level l: the first vertex new inside a face (face 0), the count per face.
  std::vector<uint32_t> interior_start_, interior_per_face_;
  // Per level l: rank inside a face of the first new interior point of row k.
  std::vector<std::vector<uint32_t>> row_start_;
};

}  // namespace semiwave
