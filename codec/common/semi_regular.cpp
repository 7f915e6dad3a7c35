#include "codec/common/semi_regular.h"

#include <string>

#include "codec/common/halfedge.h"

namespace semiwave {
namespace {

constexpr uint32_t kUnset = 0xffffffffu;

// Maps lattice points of one base face at one level to global vertex indices.
class LatticeIndexer {
 public:
  LatticeIndexer(const std::vector<Triangle>& base, const HalfedgeConnectivity& adjacency,
                 const std::vector<uint32_t>& vertex_counts, int max_level)
      : base_(base), adjacency_(adjacency), vertex_counts_(vertex_counts) {
    // Per level l: rank of the first new interior point of each row k inside a face.
    row_start_.resize(max_level + 1);
    for (int l = 1; l <= max_level; ++l) {
      const uint32_t n = 1u << l;
      std::vector<uint32_t>& rows = row_start_[l];
      rows.assign(n, 0);
      uint32_t rank = 0;
      for (uint32_t k = 1; k + 1 < n; ++k) {
        rows[k] = rank;
        const uint32_t inside = n - 1 - k;                 // i = 1 .. n-1-k
        rank += (k % 2 == 1) ? inside : (inside + 1) / 2;  // even rows: odd i only
      }
    }
  }

  // Global index of lattice point (i, k), i + k <= 2^level, of base face f.
  uint32_t vertex(uint32_t f, uint32_t i, uint32_t k, int level) const {
    const uint32_t n = 1u << level;
    const Triangle& t = base_[f];
    if (k == 0 && i == 0) return t[0];
    if (k == 0 && i == n) return t[1];
    if (i == 0 && k == n) return t[2];
    if (k == 0) return edge_vertex(3 * f + 0, i, level);
    if (i + k == n) return edge_vertex(3 * f + 1, k, level);
    if (i == 0) return edge_vertex(3 * f + 2, n - k, level);
    int l = level;
    while ((i % 2 == 0) && (k % 2 == 0)) {
      i /= 2;
      k /= 2;
      --l;
    }
    const uint64_t per_face = semi_regular_interior_points(l) - semi_regular_interior_points(l - 1);
    const uint32_t rank = row_start_[l][k] + ((k % 2 == 1) ? i - 1 : (i - 1) / 2);
    const uint64_t start = uint64_t{vertex_counts_[l - 1]} +
                           uint64_t{adjacency_.edge_count()} * (uint64_t{1} << (l - 1));
    return static_cast<uint32_t>(start + per_face * f + rank);
  }

  // Index of the point at s / 2^level along halfedge h (0 < s < 2^level).
  uint32_t edge_vertex(uint32_t h, uint32_t s, int level) const {
    const uint32_t e = adjacency_.edge(h);
    uint32_t t = adjacency_.edge_halfedge(e) == h ? s : (1u << level) - s;
    int l = level;
    while (t % 2 == 0) {
      t /= 2;
      --l;
    }
    const uint64_t per_edge = uint64_t{1} << (l - 1);
    return static_cast<uint32_t>(uint64_t{vertex_counts_[l - 1]} + per_edge * e + t / 2);
  }

  bool is_canonical(uint32_t h) const { return adjacency_.edge_halfedge(adjacency_.edge(h)) == h; }

 private:
  const std::vector<Triangle>& base_;
  const HalfedgeConnectivity& adjacency_;
  const std::vector<uint32_t>& vertex_counts_;
  std::vector<std::vector<uint32_t>> row_start_;
};

}  // namespace

uint64_t semi_regular_vertex_count(uint64_t v0, uint64_t e0, uint64_t f0, int level) {
  const uint64_t n = uint64_t{1} << level;
  return v0 + e0 * (n - 1) + f0 * semi_regular_interior_points(level);
}

uint64_t semi_regular_interior_points(int level) {
  const uint64_t n = uint64_t{1} << level;
  return (n - 1) * (n - 2) / 2;
}

Result<HalfedgeConnectivity> check_semi_regular_base(uint32_t base_vertex_count,
                                                     const std::vector<Triangle>& base_triangles,
                                                     int levels, uint64_t max_faces) {
  if (levels < 0) {
    return Status(StatusCode::kInvalidArgument,
                  "semi-regular hierarchy: negative level count " + std::to_string(levels));
  }
  if (base_triangles.empty()) {
    return Status(StatusCode::kInvalidMesh, "semi-regular hierarchy: base mesh has no triangles");
  }
  // Face limit first, on 64-bit counts, before anything level-sized exists.
  const uint64_t hard_limit = uint64_t{1} << 30;
  const uint64_t limit = max_faces < hard_limit ? max_faces : hard_limit;
  uint64_t faces = base_triangles.size();
  for (int j = 0; j < levels && faces <= limit; ++j) faces *= 4;
  if (faces > limit) {
    return Status(StatusCode::kLimitExceeded,
                  "semi-regular hierarchy: " + std::to_string(levels) + " levels of a " +
                      std::to_string(base_triangles.size()) + "-face base exceed the limit of " +
                      std::to_string(limit) + " faces");
  }
  auto adjacency_or = HalfedgeConnectivity::build(base_vertex_count, base_triangles);
  if (!adjacency_or.is_ok()) {
    return Status(StatusCode::kInvalidMesh,
                  "semi-regular hierarchy: base mesh: " + adjacency_or.status().message());
  }
  const HalfedgeConnectivity& adjacency = adjacency_or.value();
  for (uint32_t v = 0; v < base_vertex_count; ++v) {
    if (adjacency.outgoing(v) == HalfedgeConnectivity::kInvalid) {
      return Status(StatusCode::kInvalidMesh, "semi-regular hierarchy: base vertex " +
                                                  std::to_string(v) + " is in no triangle");
    }
  }
  return adjacency_or;
}

Result<SemiRegularHierarchy> SemiRegularHierarchy::build(
    uint32_t base_vertex_count, const std::vector<Triangle>& base_triangles, int levels,
    uint64_t max_faces) {
  auto adjacency_or = check_semi_regular_base(base_vertex_count, base_triangles, levels, max_faces);
  if (!adjacency_or.is_ok()) return adjacency_or.status();
  const HalfedgeConnectivity& adjacency = adjacency_or.value();

  SemiRegularHierarchy h;
  const uint64_t e0 = adjacency.edge_count();
  const uint64_t f0 = base_triangles.size();
  h.base_edge_count_ = static_cast<uint32_t>(e0);
  for (int j = 0; j <= levels; ++j) {
    h.vertex_counts_.push_back(
        static_cast<uint32_t>(semi_regular_vertex_count(base_vertex_count, e0, f0, j)));
  }
  h.triangles_.resize(levels + 1);
  h.parents_.resize(levels + 1);
  h.triangles_[0] = base_triangles;

  const LatticeIndexer indexer(base_triangles, adjacency, h.vertex_counts_, levels);
  std::vector<uint32_t> grid;  // one face's lattice, row k at offset row_offset(k)
  for (int j = 1; j <= levels; ++j) {
    const uint32_t n = 1u << j;
    const uint32_t first_new = h.vertex_counts_[j - 1];
    std::vector<Triangle>& tris = h.triangles_[j];
    tris.reserve(f0 << (2 * j));
    std::vector<std::array<uint32_t, 2>>& parents = h.parents_[j];
    parents.assign(h.vertex_counts_[j] - first_new, {kUnset, kUnset});
    auto row_offset = [n](uint32_t k) { return k * (n + 1) - k * (k - 1) / 2; };
    grid.resize(row_offset(n) + 1);
    for (uint32_t f = 0; f < f0; ++f) {
      for (uint32_t k = 0; k <= n; ++k) {
        for (uint32_t i = 0; i + k <= n; ++i) {
          const uint32_t v = indexer.vertex(f, i, k, j);
          grid[row_offset(k) + i] = v;
          if (v < first_new || ((i % 2 == 0) && (k % 2 == 0))) continue;
          // New at level j: parents are the lattice neighbours with even coordinates.
          uint32_t a, b;
          if (k == 0) {  // on halfedge 3f: canonical order = increasing i when canonical
            if (!indexer.is_canonical(3 * f)) continue;
            a = indexer.vertex(f, i - 1, 0, j);
            b = indexer.vertex(f, i + 1, 0, j);
          } else if (i + k == n) {  // halfedge 3f+1 runs with increasing k
            if (!indexer.is_canonical(3 * f + 1)) continue;
            a = indexer.vertex(f, i + 1, k - 1, j);
            b = indexer.vertex(f, i - 1, k + 1, j);
          } else if (i == 0) {  // halfedge 3f+2 runs with decreasing k
            if (!indexer.is_canonical(3 * f + 2)) continue;
            a = indexer.vertex(f, 0, k + 1, j);
            b = indexer.vertex(f, 0, k - 1, j);
          } else if (k % 2 == 0) {  // horizontal edge
            a = indexer.vertex(f, i - 1, k, j);
            b = indexer.vertex(f, i + 1, k, j);
          } else if (i % 2 == 0) {  // vertical edge
            a = indexer.vertex(f, i, k - 1, j);
            b = indexer.vertex(f, i, k + 1, j);
          } else {  // anti-diagonal edge
            a = indexer.vertex(f, i + 1, k - 1, j);
            b = indexer.vertex(f, i - 1, k + 1, j);
          }
          parents[v - first_new] = {a, b};
        }
      }
      for (uint32_t k = 0; k < n; ++k) {
        const uint32_t row = row_offset(k), up = row_offset(k + 1);
        for (uint32_t i = 0; i + k < n; ++i) {
          tris.push_back({grid[row + i], grid[row + i + 1], grid[up + i]});
          if (i + k + 1 < n) tris.push_back({grid[row + i + 1], grid[up + i + 1], grid[up + i]});
        }
      }
    }
  }

  // Domain points of the finest level: the first face containing each vertex names it.
  const uint32_t n = 1u << levels;
  const double inv = 1.0 / static_cast<double>(n);
  h.domain_points_.assign(h.vertex_counts_[levels], DomainPoint{kUnset, 0.0, 0.0});
  for (uint32_t f = 0; f < f0; ++f) {
    for (uint32_t k = 0; k <= n; ++k) {
      for (uint32_t i = 0; i + k <= n; ++i) {
        DomainPoint& p = h.domain_points_[indexer.vertex(f, i, k, levels)];
        if (p.face == kUnset) p = DomainPoint{f, i * inv, k * inv};
      }
    }
  }
  return h;
}

}  // namespace semiwave
