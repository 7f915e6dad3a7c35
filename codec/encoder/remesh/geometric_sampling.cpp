#include "codec/encoder/remesh/geometric_sampling.h"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <unordered_map>

#include "codec/common/halfedge.h"
#include "codec/encoder/parallel/parallel_for.h"
#include "codec/encoder/param/parameterize.h"
#include "codec/encoder/remesh/chart_clipping.h"
#include "codec/encoder/remesh/chart_grid.h"

namespace semiwave {
namespace {

using Lattice = std::array<int64_t, 2>;  // (i, k): the point (i, k) / 2^level of a base face

// A triangle of level j inside base face `face`: lattice cell (i, k), "up" with corners
// (i,k), (i+1,k), (i,k+1), or "down" with corners (i+1,k), (i+1,k+1), (i,k+1). Its chart maps
// those corners to the canonical c0, c1, c2.
struct Cell {
  uint32_t face = 0;
  int64_t i = 0, k = 0;
  bool down = false;
  Chart chart;
};

std::array<Lattice, 3> cell_corners(const Cell& c) {
  if (!c.down) return {Lattice{c.i, c.k}, Lattice{c.i + 1, c.k}, Lattice{c.i, c.k + 1}};
  return {Lattice{c.i + 1, c.k}, Lattice{c.i + 1, c.k + 1}, Lattice{c.i, c.k + 1}};
}

// Index of a cell among the level's cells (n = 2^level per side): rows k, each with its up and
// down cells interleaved.
size_t cell_index(uint32_t face, int64_t i, int64_t k, bool down, int64_t n) {
  return static_cast<size_t>(face) * static_cast<size_t>(n * n) +
         static_cast<size_t>(k * (2 * n - k) + 2 * i + (down ? 1 : 0));
}

// The level-0 chart of hierarchy face f: the domain face's chart with its corners renamed.
Chart base_cell_chart(const BaseDomain& domain, const BaseFaceMap& map, uint32_t f) {
  Chart chart = domain.charts[map.domain_face[f]];
  for (Vec2& uv : chart.uv) {
    const double b[3] = {1.0 - uv.x - uv.y, uv.x, uv.y};
    uv = {b[map.corner[f][1]], b[map.corner[f][2]]};
  }
  return chart;
}

Chart without_unused_vertices(Chart chart) {
  std::vector<uint32_t> remap(chart.uv.size(), UINT32_MAX);
  Chart out;
  for (Triangle& t : chart.triangles) {
    for (uint32_t& v : t) {
      if (remap[v] == UINT32_MAX) {
        remap[v] = static_cast<uint32_t>(out.uv.size());
        out.uv.push_back(chart.uv[v]);
        out.xyz.push_back(chart.xyz[v]);
      }
      v = remap[v];
    }
  }
  out.triangles = std::move(chart.triangles);
  return out;
}

bool has_flips(const Chart& chart) {
  for (const Triangle& t : chart.triangles) {
    if (!(cross(chart.uv[t[1]] - chart.uv[t[0]], chart.uv[t[2]] - chart.uv[t[0]]) > 0)) return true;
  }
  return false;
}

// The affine map taking region corners r0, r1, r2 to c0, c1, c2 applied to the piece's uv.
void map_affinely(const std::array<Vec2, 3>& r, Chart* piece) {
  const Vec2 e1 = r[1] - r[0], e2 = r[2] - r[0];
  const double det = cross(e1, e2);
  for (Vec2& uv : piece->uv) {
    const Vec2 d = uv - r[0];
    uv = {cross(d, e2) / det, cross(e1, d) / det};
  }
}

// Sander, Snyder, Gortler, Hoppe 2001: squared L2 stretch of the map of the uv triangle p onto
// the surface triangle q (the mean squared singular value of its Jacobian); HUGE_VAL if flipped.
double l2_stretch2(const std::array<Vec2, 3>& p, const std::array<Vec3, 3>& q) {
  const double area = cross(p[1] - p[0], p[2] - p[0]);
  if (!(area > 0)) return HUGE_VAL;
  const Vec3 ss = (1.0 / area) *
                  ((p[1].y - p[2].y) * q[0] + (p[2].y - p[0].y) * q[1] + (p[0].y - p[1].y) * q[2]);
  const Vec3 st = (1.0 / area) *
                  ((p[2].x - p[1].x) * q[0] + (p[0].x - p[2].x) * q[1] + (p[1].x - p[0].x) * q[2]);
  return 0.5 * (dot(ss, ss) + dot(st, st));
}

// The map's L2 stretch (area-weighted over the surface) and each vertex's (over its triangles).
double map_stretch(const Chart& piece, const std::vector<Vec2>& uv,
                   std::vector<double>* vertex_stretch) {
  std::vector<double> sum(uv.size(), 0.0), area(uv.size(), 0.0);
  double total = 0, total_area = 0;
  for (const Triangle& t : piece.triangles) {
    const double a =
        norm(cross(piece.xyz[t[1]] - piece.xyz[t[0]], piece.xyz[t[2]] - piece.xyz[t[0]]));
    const double s2 = l2_stretch2({uv[t[0]], uv[t[1]], uv[t[2]]},
                                  {piece.xyz[t[0]], piece.xyz[t[1]], piece.xyz[t[2]]});
    if (s2 == HUGE_VAL) return HUGE_VAL;
    total += a * s2;
    total_area += a;
    for (uint32_t v : t) {
      sum[v] += a * s2;
      area[v] += a;
    }
  }
  for (size_t v = 0; v < uv.size(); ++v) {
    (*vertex_stretch)[v] = area[v] > 0 ? std::sqrt(sum[v] / area[v]) : 1.0;
  }
  return total_area > 0 ? std::sqrt(total / total_area) : 0.0;
}

// Yoshizawa, Belyaev, Seidel 2004 ("A fast and simple stretch-minimizing mesh
// parameterization"): re-solves the convex-combination map with each neighbour's weight divided
// by its vertex stretch, `iterations` times, keeping the map of least L2 stretch. Weights start
// at inverse edge lengths; every map is a convex combination with the boundary fixed, so none
// flips (checked anyway). Vertices with fixed[v] keep their uv.
void reduce_stretch(const std::vector<char>& fixed, const StretchRelaxation& relaxation,
                    Chart* piece) {
  const int iterations = relaxation.iterations;
  if (iterations <= 0) return;
  const size_t n = piece->uv.size();
  std::vector<std::vector<uint32_t>> ring(n);
  for (const Triangle& t : piece->triangles) {
    for (int k = 0; k < 3; ++k) {
      ring[t[k]].push_back(t[(k + 1) % 3]);
      ring[t[k]].push_back(t[(k + 2) % 3]);
    }
  }
  std::vector<int> index(n, -1);
  int unknowns = 0;
  for (size_t v = 0; v < n; ++v) {
    std::sort(ring[v].begin(), ring[v].end());
    ring[v].erase(std::unique(ring[v].begin(), ring[v].end()), ring[v].end());
    if (!fixed[v]) index[v] = unknowns++;
  }
  if (unknowns == 0) return;
  std::vector<double> stretch(n, 1.0), scale(n, 1.0);
  double best = map_stretch(*piece, piece->uv, &stretch);
  if (!(best < HUGE_VAL)) return;
  double uv_area = 0, surface_area2 = 0;  // both doubled
  for (const Triangle& t : piece->triangles) {
    uv_area += cross(piece->uv[t[1]] - piece->uv[t[0]], piece->uv[t[2]] - piece->uv[t[0]]);
    surface_area2 +=
        norm(cross(piece->xyz[t[1]] - piece->xyz[t[0]], piece->xyz[t[2]] - piece->xyz[t[0]]));
  }
  if (!(surface_area2 > 0) || best * std::sqrt(uv_area / surface_area2) <= relaxation.threshold) {
    return;
  }
  for (int it = 0; it < iterations; ++it) {
    double largest = 0;
    for (size_t v = 0; v < n; ++v) {
      scale[v] /= std::max(stretch[v], 1e-300);
      largest = std::max(largest, scale[v]);
    }
    for (double& s : scale) s /= largest;
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(unknowns, 2);
    for (size_t i = 0; i < n; ++i) {
      if (fixed[i]) continue;
      double diagonal = 0;
      for (uint32_t j : ring[i]) {
        const double w =
            std::max(scale[j], 1e-12) / std::max(distance(piece->xyz[i], piece->xyz[j]), 1e-300);
        diagonal += w;
        if (fixed[j]) {
          rhs(index[i], 0) += w * piece->uv[j].x;
          rhs(index[i], 1) += w * piece->uv[j].y;
        } else {
          entries.emplace_back(index[i], index[j], -w);
        }
      }
      entries.emplace_back(index[i], index[i], diagonal);
    }
    Eigen::SparseMatrix<double> a(unknowns, unknowns);
    a.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> solver;
    solver.compute(a);
    if (solver.info() != Eigen::Success) return;
    const Eigen::MatrixXd x = solver.solve(rhs);
    if (solver.info() != Eigen::Success) return;
    std::vector<Vec2> uv = piece->uv;
    for (size_t v = 0; v < n; ++v) {
      if (index[v] >= 0) uv[v] = {x(index[v], 0), x(index[v], 1)};
    }
    const double candidate = map_stretch(*piece, uv, &stretch);
    if (!(candidate < best)) return;
    best = candidate;
    piece->uv = std::move(uv);
  }
}

// Re-parameterizes the clipped piece onto the canonical triangle with its sides spaced by
// surface chord length and its corners at the region's corners; false (piece left affine) when
// the piece is not a clean disc or its own map would flip a triangle.
bool reparameterize(const std::array<Vec2, 3>& region, const StretchRelaxation& relaxation,
                    Chart* piece) {
  auto adjacency = HalfedgeConnectivity::build(piece->uv.size(), piece->triangles);
  if (!adjacency.is_ok()) return false;
  const auto loops = adjacency.value().boundary_loops();
  if (loops.size() != 1 || loops[0].size() < 3) return false;
  std::vector<uint32_t> loop = loops[0];
  std::array<size_t, 3> at{};
  for (int c = 0; c < 3; ++c) {
    double best = HUGE_VAL;
    for (size_t n = 0; n < loop.size(); ++n) {
      const double d = norm(piece->uv[loop[n]] - region[c]);
      if (d < best) {
        best = d;
        at[c] = n;
      }
    }
  }
  std::rotate(loop.begin(), loop.begin() + static_cast<std::ptrdiff_t>(at[0]), loop.end());
  const size_t m = loop.size();
  const size_t c1 = (at[1] + m - at[0]) % m, c2 = (at[2] + m - at[0]) % m;
  if (!(0 < c1 && c1 < c2)) return false;  // corners out of ccw order: not the expected disc
  const param::FixedBoundary fixed = param::map_boundary_to_polygon(
      piece->xyz, loop, {0, c1, c2}, {Vec2{0, 0}, Vec2{1, 0}, Vec2{0, 1}});
  auto solved = param::parameterize(piece->xyz, piece->triangles, fixed);
  if (!solved.is_ok()) return false;
  Chart mapped = *piece;
  mapped.uv = std::move(solved.value().uv);
  if (has_flips(mapped)) return false;
  if (relaxation.iterations > 0) {
    std::vector<char> fixed_vertex(mapped.uv.size(), 0);
    for (uint32_t v : loop) fixed_vertex[v] = 1;
    reduce_stretch(fixed_vertex, relaxation, &mapped);
  }
  *piece = std::move(mapped);
  return true;
}

// A vertex a cell computed, placed unless an earlier cell placed it.
struct PlacedCorner {
  uint32_t vertex = 0;
  Vec3 position;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Status sample_geometric(const BaseDomain& domain, const SemiRegularHierarchy& hierarchy,
                        const BaseFaceMap& face_map, int geometric_levels,
                        std::vector<Vec3>* positions, std::vector<double>* level_seconds,
                        GeometricSamplingStats* stats, const StretchRelaxation& relaxation,
                        const parallel::Options& options) {
  const int levels = hierarchy.levels();
  const int g = std::min(std::max(geometric_levels, 0), levels);
  const int64_t resolution = int64_t{1} << g;  // lattice of level g
  const uint32_t faces = hierarchy.base_face_count();
  const std::vector<DomainPoint>& points = hierarchy.domain_points();
  positions->assign(points.size(), Vec3{});
  level_seconds->assign(levels + 1, 0.0);
  std::vector<char> placed(points.size(), 0);

  // Every (face, lattice point of level g) -> vertex, for all faces that hold the vertex:
  // level g's triangles come in blocks of 4^g per base face.
  auto key = [&](uint32_t face, Lattice p) {
    return (static_cast<uint64_t>(face) * static_cast<uint64_t>(resolution + 1) +
            static_cast<uint64_t>(p[1])) *
               static_cast<uint64_t>(resolution + 1) +
           static_cast<uint64_t>(p[0]);
  };
  std::unordered_map<uint64_t, uint32_t> vertex_at;
  {
    const auto& tris = hierarchy.triangles(g);
    const std::vector<Triangle>& base = hierarchy.triangles(0);
    const size_t per_face = static_cast<size_t>(resolution * resolution);
    const double scale = std::ldexp(1.0, levels);  // domain points are multiples of 2^-levels
    const int64_t step = int64_t{1} << (levels - g);
    for (size_t t = 0; t < tris.size(); ++t) {
      const auto face = static_cast<uint32_t>(t / per_face);
      for (uint32_t v : tris[t]) {
        // The vertex's point in this face's coordinates (exact: dyadic weights permuted).
        const DomainPoint& p = points[v];
        const double b[3] = {1.0 - p.u - p.v, p.u, p.v};
        double w[3] = {0, 0, 0};
        for (int c = 0; c < 3; ++c) {
          for (int d = 0; d < 3; ++d) {
            if (base[p.face][c] == base[face][d] && b[c] != 0.0) w[d] = b[c];
          }
        }
        const Lattice l{std::llround(w[1] * scale) / step, std::llround(w[2] * scale) / step};
        vertex_at.emplace(key(face, l), v);
      }
    }
  }
  auto vertex_of = [&](uint32_t face, Lattice p, int level) -> uint32_t {
    const int64_t up = int64_t{1} << (g - level);
    auto it = vertex_at.find(key(face, {p[0] * up, p[1] * up}));
    return it == vertex_at.end() ? UINT32_MAX : it->second;
  };

  // Vertices are placed by the first cell (in cell order) that holds them, as one thread would:
  // cells run on any thread and return their corners, merged here in cell order.
  auto place_first = [&](const std::vector<PlacedCorner>& corners) {
    for (const PlacedCorner& c : corners) {
      if (!placed[c.vertex]) {
        (*positions)[c.vertex] = c.position;
        placed[c.vertex] = 1;
      }
    }
  };
  const int threads = options.threads;
  auto start = std::chrono::steady_clock::now();
  std::vector<Cell> cells(faces);
  std::vector<std::vector<PlacedCorner>> corners_of(faces);
  SEMIWAVE_RETURN_IF_ERROR(parallel::parallel_for(
      faces, threads,
      [&](size_t fi) -> Status {
        const auto f = static_cast<uint32_t>(fi);
        cells[f].face = f;
        cells[f].chart = base_cell_chart(domain, face_map, f);
        if (relaxation.iterations > 0) {  // the base chart too: its inner splits follow the surface
          auto adjacency =
              HalfedgeConnectivity::build(cells[f].chart.uv.size(), cells[f].chart.triangles);
          if (adjacency.is_ok()) {
            std::vector<char> fixed_vertex(cells[f].chart.uv.size(), 0);
            for (const auto& loop : adjacency.value().boundary_loops()) {
              for (uint32_t v : loop) fixed_vertex[v] = 1;
            }
            reduce_stretch(fixed_vertex, relaxation, &cells[f].chart);
          }
        }
        const ChartGrid grid(cells[f].chart);
        const std::array<Vec2, 3> corners{Vec2{0, 0}, Vec2{1, 0}, Vec2{0, 1}};
        const auto lattice = cell_corners(cells[f]);
        for (int c = 0; c < 3; ++c) {
          const uint32_t v = vertex_of(f, lattice[c], 0);
          if (v == UINT32_MAX) {
            return Status(StatusCode::kInternal, "base vertex not in the lattice");
          }
          corners_of[f].push_back({v, locate_in_chart(grid, corners[c])});
        }
        return Status::ok();
      },
      options.progress_for("base charts")));
  for (const auto& corners : corners_of) place_first(corners);
  (*level_seconds)[0] = seconds_since(start);

  // Children of a cell in its own canonical coordinates: corners c0, c1, c2, midpoints m01,
  // m12, m20; as lattice points of the next level they are 2 * corner and corner sums.
  const Vec2 c0{0, 0}, c1{1, 0}, c2{0, 1}, m01{0.5, 0}, m12{0.5, 0.5}, m20{0, 0.5};
  for (int level = 0; level < g; ++level) {
    start = std::chrono::steady_clock::now();
    const int64_t n = int64_t{1} << (level + 1);
    std::vector<Cell> next(static_cast<size_t>(faces) * static_cast<size_t>(n * n));
    corners_of.assign(cells.size(), {});
    std::vector<std::array<size_t, 2>> cell_stats(cells.size(), {0, 0});  // subcharts, fallbacks
    SEMIWAVE_RETURN_IF_ERROR(parallel::parallel_for(
        cells.size(), threads,
        [&](size_t ci) -> Status {
          const Cell& cell = cells[ci];
          const auto lc = cell_corners(cell);
          auto twice = [](Lattice a) { return Lattice{2 * a[0], 2 * a[1]}; };
          auto sum = [](Lattice a, Lattice b) { return Lattice{a[0] + b[0], a[1] + b[1]}; };
          const Lattice L0 = twice(lc[0]), L1 = twice(lc[1]), L2 = twice(lc[2]);
          const Lattice M01 = sum(lc[0], lc[1]), M12 = sum(lc[1], lc[2]), M20 = sum(lc[2], lc[0]);
          struct Child {
            std::array<Vec2, 3> region;
            std::array<Lattice, 3> lattice;
          };
          const std::array<Child, 4> children{
              Child{{c0, m01, m20}, {L0, M01, M20}}, Child{{m01, c1, m12}, {M01, L1, M12}},
              Child{{m20, m12, c2}, {M20, M12, L2}}, Child{{m01, m12, m20}, {M01, M12, M20}}};
          const ChartGrid grid(cell.chart);
          for (const Child& child : children) {
            for (int c = 0; c < 3; ++c) {
              const uint32_t v = vertex_of(cell.face, child.lattice[c], level + 1);
              if (v == UINT32_MAX) {
                return Status(
                    StatusCode::kInternal,
                    "geometric level " + std::to_string(level + 1) + ": lattice point missing");
              }
              corners_of[ci].push_back({v, locate_in_chart(grid, child.region[c])});
            }
            // Which cell of the next level the child is: its lattice corners tell up from down.
            // Up cells hold the lattice point (min i, min k) of their corners, down cells do not.
            Cell out;
            out.face = cell.face;
            out.i = std::min({child.lattice[0][0], child.lattice[1][0], child.lattice[2][0]});
            out.k = std::min({child.lattice[0][1], child.lattice[1][1], child.lattice[2][1]});
            out.down = true;
            for (const Lattice& l : child.lattice) {
              if (l[0] == out.i && l[1] == out.k) out.down = false;
            }
            // Re-parameterize the child's region on its own (clip, then map by arclength).
            Chart piece = without_unused_vertices(clip_chart(grid, child.region));
            ++cell_stats[ci][0];
            if (!reparameterize(child.region, relaxation, &piece)) {
              ++cell_stats[ci][1];
              piece = without_unused_vertices(clip_chart(grid, child.region));
              map_affinely(child.region, &piece);
            }
            // Corner order of the child must be the cell's canonical order.
            const auto expected = cell_corners(out);
            if (expected[0] != child.lattice[0] || expected[1] != child.lattice[1] ||
                expected[2] != child.lattice[2]) {
              // Rotate the piece's parameter plane so the cell's corners are c0, c1, c2.
              int shift = 0;
              while (shift < 3 && child.lattice[shift] != expected[0]) ++shift;
              if (shift == 3) return Status(StatusCode::kInternal, "child cell corners mismatch");
              for (Vec2& uv : piece.uv) {
                const double bc[3] = {1.0 - uv.x - uv.y, uv.x, uv.y};
                uv = {bc[(shift + 1) % 3], bc[(shift + 2) % 3]};
              }
            }
            out.chart = std::move(piece);
            next[cell_index(out.face, out.i, out.k, out.down, n)] = std::move(out);
          }
          return Status::ok();
        },
        options.progress_for("level " + std::to_string(level + 1) + " regions")));
    for (size_t ci = 0; ci < cells.size(); ++ci) {
      place_first(corners_of[ci]);
      stats->subcharts += cell_stats[ci][0];
      stats->affine_fallbacks += cell_stats[ci][1];
    }
    corners_of.clear();
    cells = std::move(next);
    (*level_seconds)[level + 1] = seconds_since(start);
  }

  // Parametric levels: every remaining vertex at its place in its level-g cell's map. The
  // cells' grids are built first (in parallel), then vertices are placed in parallel.
  std::vector<std::unique_ptr<ChartGrid>> grids(cells.size());
  const double to_lattice = static_cast<double>(resolution);
  auto cell_of = [&](uint32_t v, Vec2* local) {
    const DomainPoint& p = points[v];
    const double x = p.u * to_lattice, y = p.v * to_lattice;
    int64_t i = std::min(static_cast<int64_t>(std::floor(x)), resolution - 1);
    int64_t k = std::min(static_cast<int64_t>(std::floor(y)), resolution - 1);
    if (i + k > resolution - 1) {  // on the far side: the up cell just before it
      if (i > 0) {
        --i;
      } else {
        --k;
      }
    }
    const double fx = x - static_cast<double>(i), fy = y - static_cast<double>(k);
    const bool down = fx + fy > 1.0;
    *local = down ? Vec2{fy - 1.0 + fx, 1.0 - fx} : Vec2{fx, fy};
    return cell_index(p.face, i, k, down, resolution);
  };
  if (g < levels) {
    std::vector<char> needed(cells.size(), 0);
    for (uint32_t v = hierarchy.vertex_count(g); v < hierarchy.vertex_count(levels); ++v) {
      Vec2 local;
      needed[cell_of(v, &local)] = 1;
    }
    SEMIWAVE_RETURN_IF_ERROR(parallel::parallel_for(
        cells.size(), threads,
        [&](size_t c) {
          if (needed[c]) grids[c] = std::make_unique<ChartGrid>(cells[c].chart);
          return Status::ok();
        },
        options.progress_for("cell grids")));
  }
  constexpr uint32_t kVerticesPerItem = 4096;
  for (int level = g + 1; level <= levels; ++level) {
    start = std::chrono::steady_clock::now();
    const uint32_t first = hierarchy.vertex_count(level - 1), end = hierarchy.vertex_count(level);
    const size_t items = (end - first + kVerticesPerItem - 1) / kVerticesPerItem;
    SEMIWAVE_RETURN_IF_ERROR(parallel::parallel_for(
        items, threads,
        [&](size_t item) {
          const auto from = static_cast<uint32_t>(first + item * kVerticesPerItem);
          const uint32_t to = std::min(end, from + kVerticesPerItem);
          for (uint32_t v = from; v < to; ++v) {
            Vec2 local;
            const size_t c = cell_of(v, &local);
            (*positions)[v] = locate_in_chart(*grids[c], local);
            placed[v] = 1;
          }
          return Status::ok();
        },
        options.progress_for("level " + std::to_string(level) + " samples")));
    (*level_seconds)[level] = seconds_since(start);
  }
  for (size_t v = 0; v < placed.size(); ++v) {
    if (!placed[v]) {
      return Status(StatusCode::kInternal, "vertex " + std::to_string(v) + " was not sampled");
    }
  }
  return Status::ok();
}

}  // namespace semiwave
