#include "codec/common/semi_regular_layout.h"

#include "codec/common/halfedge.h"
#include "codec/common/semi_regular.h"

namespace semiwave {
namespace {

uint32_t row_offset(uint32_t n, uint32_t k) { return k * (n + 1) - k * (k - 1) / 2; }

uint32_t trailing_zeros(uint32_t x) { return static_cast<uint32_t>(__builtin_ctz(x)); }

}  // namespace

Result<SemiRegularLayout> SemiRegularLayout::build(uint32_t base_vertex_count,
                                                   const std::vector<Triangle>& base_triangles,
                                                   int levels, uint64_t max_faces) {
  auto adjacency_or = check_semi_regular_base(base_vertex_count, base_triangles, levels, max_faces);
  if (!adjacency_or.is_ok()) return adjacency_or.status();
  const HalfedgeConnectivity& adjacency = adjacency_or.value();
  SemiRegularLayout out;
  out.valence_.assign(base_vertex_count, 0);
  out.boundary_vertex_.assign(base_vertex_count, 0);
  for (uint32_t v = 0; v < base_vertex_count; ++v) {
    out.boundary_vertex_[v] = adjacency.is_boundary_vertex(v) ? 1 : 0;
  }
  out.base_ = base_triangles;
  out.edge_count_ = static_cast<uint32_t>(adjacency.edge_count());
  const auto hcount = static_cast<uint32_t>(adjacency.halfedge_count());
  out.twin_.resize(hcount);
  out.edge_of_.resize(hcount);
  out.canonical_.resize(hcount);
  for (uint32_t h = 0; h < hcount; ++h) {
    out.twin_[h] = adjacency.twin(h);
    out.edge_of_[h] = adjacency.edge(h);
    out.canonical_[h] = adjacency.edge_halfedge(adjacency.edge(h)) == h ? 1 : 0;
    ++out.valence_[adjacency.from_vertex(h)];
  }
  for (int j = 0; j <= levels; ++j) {
    out.vertex_counts_.push_back(static_cast<uint32_t>(
        semi_regular_vertex_count(base_vertex_count, out.edge_count_, base_triangles.size(), j)));
  }
  // With at most 2^30 faces (checked above) every index fits 32 bits.
  out.interior_start_.assign(levels + 1, 0);
  out.interior_per_face_.assign(levels + 1, 0);
  for (int l = 1; l <= levels; ++l) {
    const uint64_t start = static_cast<uint64_t>(out.vertex_counts_[l - 1]) +
                           (static_cast<uint64_t>(out.edge_count_) << (l - 1));
    out.interior_start_[l] = static_cast<uint32_t>(start);
    out.interior_per_face_[l] = static_cast<uint32_t>(semi_regular_interior_points(l) -
                                                      semi_regular_interior_points(l - 1));
  }
  out.row_start_.resize(levels + 1);
  for (int l = 1; l <= levels; ++l) {
    const uint32_t n = 1u << l;
    std::vector<uint32_t>& rows = out.row_start_[l];
    rows.assign(n, 0);
    uint32_t rank = 0;
    for (uint32_t k = 1; k + 1 < n; ++k) {
      rows[k] = rank;
      const uint32_t inside = n - 1 - k;                 // i = 1 .. n-1-k
      rank += (k % 2 == 1) ? inside : (inside + 1) / 2;  // even rows: odd i only
    }
  }
  return out;
}

uint32_t SemiRegularLayout::first_interior_vertex(int level, uint32_t f) const {
  return interior_start_[level] + interior_per_face_[level] * f;
}

uint32_t SemiRegularLayout::edge_vertex(uint32_t h, uint32_t s, int level) const {
  uint32_t t = canonical_[h] ? s : (1u << level) - s;
  const uint32_t z = trailing_zeros(t);
  const int l = level - static_cast<int>(z);
  t >>= z;
  return static_cast<uint32_t>(uint64_t{vertex_counts_[l - 1]} +
                               (uint64_t{edge_of_[h]} << (l - 1)) + t / 2);
}

uint32_t SemiRegularLayout::vertex(uint32_t f, uint32_t i, uint32_t k, int level) const {
  const uint32_t n = 1u << level;
  const Triangle& t = base_[f];
  if (k == 0 && i == 0) return t[0];
  if (k == 0 && i == n) return t[1];
  if (i == 0 && k == n) return t[2];
  if (k == 0) return edge_vertex(3 * f + 0, i, level);
  if (i + k == n) return edge_vertex(3 * f + 1, k, level);
  if (i == 0) return edge_vertex(3 * f + 2, n - k, level);
  const uint32_t z = trailing_zeros(i | k);
  const int l = level - static_cast<int>(z);
  i >>= z;
  k >>= z;
  return first_interior_vertex(l, f) + row_start_[l][k] + ((k % 2 == 1) ? i - 1 : (i - 1) / 2);
}

void SemiRegularLayout::face_lattice(uint32_t f, int level, uint32_t* grid) const {
  // Level by level: each point keeps its index at the finer levels, so level l's lattice is
  // level l - 1's spread to even coordinates plus the points new at l.
  const Triangle& t = base_[f];
  grid[0] = t[0];
  grid[1] = t[1];
  grid[2] = t[2];
  for (int l = 1; l <= level; ++l) {
    const uint32_t n = 1u << l, m = n / 2;
    // Point (i, k) of the coarse lattice moves to (2i, 2k), never to an earlier slot
    // (the gap is 3/2 k (n + 1 - k) + i): going backwards reads each before it is overwritten.
    for (uint32_t k = m + 1; k-- > 0;) {
      const uint32_t* from = grid + row_offset(m, k);
      uint32_t* to = grid + row_offset(n, 2 * k);
      for (uint32_t i = m - k + 1; i-- > 0;) to[2 * i] = from[i];
    }
    // The sides' odd points are new at l: vertex (level l - 1 count) + edge * 2^(l-1) + s / 2
    // along the canonical direction.
    const uint32_t sides_first = vertex_counts_[l - 1];
    uint32_t side_base[3];
    for (uint32_t s = 0; s < 3; ++s) side_base[s] = sides_first + (edge_of_[3 * f + s] << (l - 1));
    for (uint32_t s = 1; s < n; s += 2) {
      const auto along = [&](uint32_t side) {
        return side_base[side] + (canonical_[3 * f + side] ? s : n - s) / 2;
      };
      grid[s] = along(0);
      grid[row_offset(n, s) + n - s] = along(1);
      grid[row_offset(n, n - s)] = along(2);
    }
    // Interior points new at l, in the spec's row-major order: every point of an odd row,
    // the odd points of an even one.
    uint32_t next_new = first_interior_vertex(l, f);
    for (uint32_t k = 1; k + 1 < n; ++k) {
      uint32_t* row = grid + row_offset(n, k) + 1;
      const uint32_t inside = n - 1 - k;  // points i = 1 .. n - 1 - k
      if (k % 2 == 1) {
        for (uint32_t j = 0; j < inside; ++j) row[j] = next_new + j;
        next_new += inside;
      } else {
        const uint32_t odd = (inside + 1) / 2;
        for (uint32_t j = 0; j < odd; ++j) row[2 * j] = next_new + j;
        next_new += odd;
      }
    }
  }
}

void SemiRegularLayout::write_triangles(int level, uint32_t* out) const {
  write_triangles(level, 0, base_face_count(), out);
}

void SemiRegularLayout::write_triangles(int level, uint32_t first_face, uint32_t last_face,
                                        uint32_t* out) const {
  const uint32_t n = 1u << level;
  std::vector<uint32_t> grid(row_offset(n, n) + 1);
  for (uint32_t f = first_face; f < last_face; ++f) {
    face_lattice(f, level, grid.data());
    for (uint32_t k = 0; k < n; ++k) {
      const uint32_t* row = grid.data() + row_offset(n, k);
      const uint32_t* up = grid.data() + row_offset(n, k + 1);
      const uint32_t last = n - 1 - k;  // the last i of the row has no second triangle
      for (uint32_t i = 0; i < last; ++i) {
        out[0] = row[i];
        out[1] = row[i + 1];
        out[2] = up[i];
        out[3] = row[i + 1];
        out[4] = up[i + 1];
        out[5] = up[i];
        out += 6;
      }
      out[0] = row[last];
      out[1] = row[last + 1];
      out[2] = up[last];
      out += 3;
    }
  }
}

}  // namespace semiwave
