#include "codec/encoder/tiling/voronoi_tiling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "codec/encoder/tiling/decimation_sites.h"
#include "codec/encoder/tiling/tile_growth.h"
#include "codec/encoder/tiling/tiling_analysis.h"

namespace semiwave {
namespace {

using namespace tiling_internal;

constexpr uint32_t kMinComponentFaces = 8;  // below this a component cannot hold 4 disc tiles
// Automatic size: about 80 input faces per tile, at most the seed paper's ~250 base faces.
constexpr int kAutomaticMaxBaseFaces = 250;
constexpr int kAutomaticFacesPerBaseFace = 40;
// Repair: bounded everywhere, so a mesh that cannot be tiled ends in an error, not a hang.
constexpr int kMaxRepairRounds = 200;
constexpr int kMaxCrowdingPasses = 8;
constexpr uint32_t kMaxComponentRounds = 25;  // rounds with violations before a fresh start
constexpr uint32_t kMaxComponentRestarts = 12;
// Pruning of slivers (tiles below kSmallTile of their component's mean tile area).
constexpr double kSmallTile = 0.2;
constexpr int kPruneAttempts = 12;
constexpr int kPruneRepairRounds = 8;    // a pruned tiling must come back valid quickly
constexpr double kSizeTolerance = 1.25;  // base faces over target that trigger a second placement
// Decimation-guided sites only up to this many input faces: beyond, the decimation would cost
// several times the rest of the encoder's base domain (1.3 s of CPU at 75k faces).
constexpr uint32_t kMaxDecimationFaces = 1u << 17;

struct SiteSet {
  std::vector<uint32_t> sites;
  std::vector<uint32_t> site_of;  // per vertex: its tile or kNone
  std::vector<uint8_t> pinned;    // per vertex (or empty): a site relaxation must not move

  void add(uint32_t v) {
    site_of[v] = static_cast<uint32_t>(sites.size());
    sites.push_back(v);
  }
};

// Interior sites keep off the boundary strip (tiles of interior sites must not touch a
// boundary) and, unless `crowded` (small components of coarse meshes may need it), away from
// other sites (next to one they make slivers); boundary sites sit on the boundary.
bool eligible(const MeshGraph& graph, SiteSet& set, uint32_t v, bool boundary_site,
              bool crowded = false) {
  if (boundary_site != (graph.boundary_vertex[v] != 0)) return false;
  if (!boundary_site && graph.near_boundary[v]) return false;
  if (!boundary_site && !crowded) {
    for (uint32_t i = graph.vertex_start[v]; i < graph.vertex_start[v + 1]; ++i) {
      if (set.site_of[graph.vertex_neighbors[i]] != kNone) return false;
    }
  }
  return can_add_site(graph, set.site_of, v);
}

// `vertices` and every vertex within `rings` edges of them.
std::vector<uint32_t> grow_by_rings(const MeshGraph& graph, std::vector<uint32_t> vertices,
                                    int rings) {
  std::vector<uint8_t> in(graph.vertex_count(), 0);
  for (uint32_t v : vertices) in[v] = 1;
  size_t begin = 0;
  for (int r = 0; r < rings; ++r) {
    const size_t end = vertices.size();
    for (size_t k = begin; k < end; ++k) {
      const uint32_t v = vertices[k];
      for (uint32_t i = graph.vertex_start[v]; i < graph.vertex_start[v + 1]; ++i) {
        const uint32_t w = graph.vertex_neighbors[i];
        if (!in[w]) {
          in[w] = 1;
          vertices.push_back(w);
        }
      }
    }
    begin = end;
  }
  return vertices;
}

// Number of sites each component should start with for `target` base faces overall: a
// triangulation with V vertices, Vb of them on the boundary, and Euler characteristic X has
// F = 2 (V - X) - Vb faces.
std::vector<uint32_t> sites_per_component(const MeshGraph& graph, int target,
                                          std::vector<uint32_t>* boundary_sites_per_loop) {
  double total_area = 0;
  for (double a : graph.component_area) total_area += a;
  std::vector<uint32_t> counts(graph.component_count);
  boundary_sites_per_loop->assign(graph.loops.size(), 3);
  for (uint32_t c = 0; c < graph.component_count; ++c) {
    const double faces = target * (total_area > 0 ? graph.component_area[c] / total_area : 1.0);
    const double area_per_site = graph.component_area[c] / std::max(2.0, faces / 2);
    const double spacing = std::sqrt(2.0 * area_per_site / std::sqrt(3.0));
    uint32_t boundary_sites = 0;
    for (uint32_t l = 0; l < graph.loops.size(); ++l) {
      const std::vector<uint32_t>& loop = graph.loops[l];
      if (graph.vertex_component[loop.front()] != c) continue;
      double length = 0;
      for (size_t i = 0; i < loop.size(); ++i) {
        length += distance(graph.mesh->positions[loop[i]],
                           graph.mesh->positions[loop[(i + 1) % loop.size()]]);
      }
      const auto k = static_cast<uint32_t>(std::lround(length / spacing));
      (*boundary_sites_per_loop)[l] =
          std::max<uint32_t>(3, std::min<uint32_t>(k, static_cast<uint32_t>(loop.size() / 2)));
      boundary_sites += (*boundary_sites_per_loop)[l];
    }
    const double wanted = faces / 2 + graph.component_euler[c] + boundary_sites / 2.0;
    const uint32_t minimum = std::max<uint32_t>(4, boundary_sites + 1);
    const uint32_t maximum = std::max(minimum, graph.component_faces[c] / 20);
    counts[c] =
        std::clamp(static_cast<uint32_t>(std::max(0.0, std::round(wanted))), minimum, maximum);
  }
  return counts;
}

// Boundary sites evenly spaced by arc length along every loop, feature corners, the decimation
// survivors options.decimation_spacing admits (pinned against relaxation), then geodesic
// farthest-point sampling inside each component.
// `only`: place the sites of that component alone (kNone: of every component).
void place_initial_sites(const MeshGraph& graph, int target, const TilingOptions& options,
                         uint32_t only, SiteSet* set) {
  const uint32_t seed = options.seed;
  std::vector<uint32_t> per_loop;
  const std::vector<uint32_t> per_component = sites_per_component(graph, target, &per_loop);
  for (uint32_t l = 0; l < graph.loops.size(); ++l) {
    const std::vector<uint32_t>& loop = graph.loops[l];
    if (only != kNone && graph.vertex_component[loop.front()] != only) continue;
    std::vector<double> arc(loop.size() + 1, 0.0);
    for (size_t i = 0; i < loop.size(); ++i) {
      arc[i + 1] = arc[i] + distance(graph.mesh->positions[loop[i]],
                                     graph.mesh->positions[loop[(i + 1) % loop.size()]]);
    }
    for (uint32_t j = 0; j < per_loop[l]; ++j) {
      const double offset = std::fmod(0.6180339887498949 * (seed - 1), 1.0);
      const double wanted = arc.back() * (j + offset) / per_loop[l];
      // Nearest loop vertex to that arc length that can take a site.
      size_t best = loop.size();
      double best_gap = std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < loop.size(); ++i) {
        const double gap = std::abs(arc[i] - wanted);
        if (gap < best_gap && eligible(graph, *set, loop[i], true)) {
          best_gap = gap;
          best = i;
        }
      }
      if (best < loop.size()) set->add(loop[best]);
    }
  }

  VertexDistances distances(graph);
  distances.add_sources(set->sites);
  // Feature corners first (a base vertex there keeps a CAD corner sharp at every level), as
  // long as they are apart by half the site spacing and take at most half of the budget.
  std::vector<uint32_t> corners_placed(graph.component_count, 0);
  for (uint32_t v = 0; v < graph.vertex_count(); ++v) {
    if (!graph.feature_corner[v]) continue;
    const uint32_t c = graph.vertex_component[v];
    if ((only != kNone && c != only) || 2 * (corners_placed[c] + 1) > per_component[c]) continue;
    const double area_per_site = graph.component_area[c] / per_component[c];
    const double spacing = std::sqrt(2.0 * area_per_site / std::sqrt(3.0));
    if (distances[v] < 0.5 * spacing || !eligible(graph, *set, v, false)) continue;
    set->add(v);
    distances.add_source(v);
    ++corners_placed[c];
  }
  std::vector<std::vector<uint32_t>> component_vertices(graph.component_count);
  for (uint32_t v = 0; v < graph.vertex_count(); ++v) {
    if (graph.vertex_used[v]) component_vertices[graph.vertex_component[v]].push_back(v);
  }
  std::vector<uint32_t> placed(graph.component_count, 0);
  for (uint32_t s : set->sites) ++placed[graph.vertex_component[s]];
  if (options.decimation_spacing > 0 && graph.face_count() <= kMaxDecimationFaces) {
    size_t budget = 0;
    for (uint32_t c = 0; c < graph.component_count; ++c) {
      if (only == kNone || c == only) budget += per_component[c];
    }
    set->pinned.assign(graph.vertex_count(), 0);
    for (uint32_t v : decimation_survivors(*graph.mesh, budget)) {
      if (v >= graph.vertex_count() || !graph.vertex_used[v]) continue;
      const uint32_t c = graph.vertex_component[v];
      if ((only != kNone && c != only) || placed[c] >= per_component[c]) continue;
      const double area_per_site = graph.component_area[c] / per_component[c];
      const double spacing = std::sqrt(2.0 * area_per_site / std::sqrt(3.0));
      if (distances[v] < options.decimation_spacing * spacing || !eligible(graph, *set, v, false))
        continue;
      set->add(v);
      set->pinned[v] = 1;
      distances.add_source(v);
      ++placed[c];
    }
  }
  const std::vector<uint32_t> boundary_placed = placed;
  const bool fresh_start = only != kNone;
  for (uint32_t c = 0; c < graph.component_count; ++c) {
    if (only != kNone && c != only) continue;
    const std::vector<uint32_t>& vs = component_vertices[c];
    while (placed[c] < per_component[c]) {
      uint32_t best = kNone;
      if (placed[c] == 0 || (fresh_start && placed[c] == boundary_placed[c])) {
        // First site of a closed component (or of any component when it starts afresh): a
        // seed-dependent vertex.
        for (size_t i = 0; i < vs.size() && best == kNone; ++i) {
          const uint32_t v = vs[(uint64_t{seed} * 2654435761u + i) % vs.size()];
          if (eligible(graph, *set, v, false)) best = v;
        }
      } else {
        double best_distance = -1;
        for (uint32_t v : vs) {
          if (distances[v] > best_distance && eligible(graph, *set, v, false)) {
            best_distance = distances[v];
            best = v;
          }
        }
      }
      if (best == kNone) break;  // the repair rounds add what the conditions need
      set->add(best);
      distances.add_source(best);
      ++placed[c];
    }
  }
}

// One Lloyd-like step: each interior site moves to the vertex inside its tile nearest the tile's
// area-weighted centroid; each boundary site to the arc-length middle of its boundary chain.
void relax_sites(const MeshGraph& graph, const std::vector<uint32_t>& face_tile, SiteSet* set) {
  const size_t nt = set->sites.size();
  std::vector<Vec3> weighted(nt);
  std::vector<double> area(nt, 0.0);
  for (uint32_t f = 0; f < graph.face_count(); ++f) {
    weighted[face_tile[f]] += graph.face_area[f] * graph.centroid[f];
    area[face_tile[f]] += graph.face_area[f];
  }
  std::vector<uint32_t> target(set->sites);
  std::vector<double> best(nt, std::numeric_limits<double>::infinity());
  for (uint32_t v = 0; v < graph.vertex_count(); ++v) {
    if (!graph.vertex_used[v] || graph.near_boundary[v]) continue;
    const uint32_t t = face_tile[graph.fan_face(v, 0)];
    if (graph.boundary_vertex[set->sites[t]] || area[t] <= 0) continue;
    bool inside = true;
    for (uint32_t i = 1; i < graph.fan_size(v) && inside; ++i)
      inside = face_tile[graph.fan_face(v, i)] == t;
    if (!inside) continue;
    const double d = squared_norm(graph.mesh->positions[v] - (1.0 / area[t]) * weighted[t]);
    if (d < best[t]) {
      best[t] = d;
      target[t] = v;
    }
  }
  for (const std::vector<uint32_t>& loop : graph.loops) {
    const size_t n = loop.size();
    auto edge_tile = [&](size_t i) { return face_tile[graph.fan_face(loop[i % n], 0)]; };
    size_t start = 0;
    while (start < n && edge_tile(start) == edge_tile(start + n - 1)) ++start;
    if (start == n) continue;  // one tile around the whole loop: a violation the repair handles
    for (size_t i = 0; i < n;) {
      const uint32_t t = edge_tile(start + i);
      size_t m = 0;
      while (i + m < n && edge_tile(start + i + m) == t) ++m;
      // Run of m edges from loop[start + i] to loop[start + i + m].
      double length = 0;
      std::vector<double> arc{0.0};
      bool holds_site = false;
      for (size_t k = 0; k <= m; ++k) {
        const uint32_t v = loop[(start + i + k) % n];
        holds_site = holds_site || v == set->sites[t];
        if (k > 0) {
          length += distance(graph.mesh->positions[loop[(start + i + k - 1) % n]],
                             graph.mesh->positions[v]);
          arc.push_back(length);
        }
      }
      if (holds_site && graph.boundary_vertex[set->sites[t]]) {
        size_t mid = 0;
        for (size_t k = 0; k <= m; ++k) {
          if (std::abs(arc[k] - length / 2) < std::abs(arc[mid] - length / 2)) mid = k;
        }
        target[t] = loop[(start + i + mid) % n];
      }
      i += m;
    }
  }
  for (uint32_t t = 0; t < nt; ++t) {
    const uint32_t old = set->sites[t];
    if (target[t] == old || graph.feature_corner[old] || (!set->pinned.empty() && set->pinned[old]))
      continue;
    set->site_of[old] = kNone;
    if (eligible(graph, *set, target[t], graph.boundary_vertex[old] != 0)) {
      set->sites[t] = target[t];
      set->site_of[target[t]] = t;
    } else {
      set->site_of[old] = t;
    }
  }
}

// Grows tiles and adds sites (or, when `fresh_starts`, starts a stuck component afresh) until
// every condition holds, for at most `max_rounds` rounds.
Result<Tiling> repair_tiling(const MeshGraph& graph, int target, uint32_t seed, SiteSet set,
                             int max_rounds = kMaxRepairRounds, bool fresh_starts = true) {
  const size_t vertex_count = graph.vertex_count();
  FaceTiles tiles;
  std::vector<uint32_t> restarts(graph.component_count, 0);
  std::vector<uint32_t> rounds_in_violation(graph.component_count, 0);
  std::string last_problem = "no tiling attempted";
  for (int round = 0; round < max_rounds; ++round) {
    Status grown = grow_tiles(graph, set.sites, &tiles);
    if (!grown.is_ok()) return Status(StatusCode::kInternal, "tiling: " + grown.message());
    for (int pass = 0; pass < kMaxCrowdingPasses; ++pass) {
      if (resolve_crowded_vertices(graph, &tiles) == 0) break;
    }
    TilingAnalysis analysis = analyze_tiling(graph, set.sites, tiles.tile);
    if (analysis.violations.empty()) {
      Tiling result;
      result.sites = set.sites;
      result.face_tile = std::move(tiles.tile);
      result.base_triangles = std::move(analysis.base_triangles);
      result.corner_vertex = std::move(analysis.corner_vertex);
      return result;
    }
    last_problem = analysis.violations.front().message;
    // One new site per violation, at the candidate farthest from the sites; vertices near a
    // site added this round are skipped so one problem does not get several sites.
    VertexDistances distances(graph);
    distances.add_sources(set.sites);
    std::vector<uint8_t> blocked(vertex_count, 0);
    std::vector<uint8_t> stuck(graph.component_count, 0), troubled(graph.component_count, 0);
    for (const Violation& violation : analysis.violations) {
      const uint32_t component =
          graph.vertex_component[violation.candidates.empty() ? set.sites.front()
                                                              : violation.candidates.front()];
      troubled[component] = 1;
      uint32_t best = kNone;
      // The violation's own vertices first, then a wider area, then (crowded spots of coarse
      // meshes) next to other sites.
      for (int attempt = 0; attempt < 6 && best == kNone; ++attempt) {
        const bool crowded = attempt >= 3;
        for (uint32_t v : grow_by_rings(graph, violation.candidates, 2 * (attempt % 3))) {
          if (blocked[v] || (violation.on_boundary && !graph.boundary_vertex[v])) continue;
          if (best != kNone && distances[v] <= distances[best]) continue;
          if (eligible(graph, set, v, graph.boundary_vertex[v] != 0, crowded)) best = v;
        }
      }
      if (best == kNone) {
        stuck[component] = 1;
        continue;
      }
      set.add(best);
      distances.add_source(best);
      for (uint32_t w : grow_by_rings(graph, {best}, 2)) blocked[w] = 1;
    }
    // A component that cannot be repaired, or takes too long, starts again from other sites.
    for (uint32_t c = 0; c < graph.component_count; ++c) {
      rounds_in_violation[c] = troubled[c] ? rounds_in_violation[c] + 1 : 0;
      if (!stuck[c] && rounds_in_violation[c] <= kMaxComponentRounds) continue;
      if (!fresh_starts || ++restarts[c] > kMaxComponentRestarts) {
        return Status(StatusCode::kLimitExceeded,
                      "cannot tile component " + std::to_string(c) + " (" +
                          std::to_string(graph.component_faces[c]) + " faces) after " +
                          std::to_string(kMaxComponentRestarts) +
                          " fresh starts; last problem: " + last_problem);
      }
      SiteSet kept;
      kept.site_of.assign(vertex_count, kNone);
      for (uint32_t s : set.sites) {
        if (graph.vertex_component[s] != c) kept.add(s);
      }
      TilingOptions fresh;  // a fresh start samples by distance alone, from another seed
      fresh.seed = seed + 7919 * restarts[c];
      place_initial_sites(graph, target, fresh, c, &kept);
      set = std::move(kept);
      rounds_in_violation[c] = 0;
    }
  }
  return Status(StatusCode::kLimitExceeded, "cannot tile the mesh within " +
                                                std::to_string(max_rounds) +
                                                " repair rounds; last problem: " + last_problem);
}

// Area of every tile.
std::vector<double> tile_areas(const MeshGraph& graph, const Tiling& tiling) {
  std::vector<double> area(tiling.sites.size(), 0.0);
  for (uint32_t f = 0; f < graph.face_count(); ++f) area[tiling.face_tile[f]] += graph.face_area[f];
  return area;
}

// Smallest tile area relative to the mean tile area of its component.
double smallest_relative_area(const MeshGraph& graph, const Tiling& tiling) {
  const std::vector<double> area = tile_areas(graph, tiling);
  std::vector<uint32_t> count(graph.component_count, 0);
  for (uint32_t s : tiling.sites) ++count[graph.vertex_component[s]];
  double smallest = std::numeric_limits<double>::infinity();
  for (uint32_t t = 0; t < tiling.sites.size(); ++t) {
    const uint32_t c = graph.vertex_component[tiling.sites[t]];
    smallest = std::min(smallest, area[t] * count[c] / graph.component_area[c]);
  }
  return smallest;
}

// Repair rounds can leave slivers (a site added to cut a thin handle or a short second chain).
// Drops the site of the smallest tiles one at a time and repairs again; keeps the result when it
// is valid and has fewer sites, or as many and a larger smallest tile.
// Sites in `keep` (per vertex, may be empty) are never dropped.
void prune_small_tiles(const MeshGraph& graph, int target, uint32_t seed, Tiling* tiling,
                       const std::vector<uint8_t>& keep = {}) {
  std::vector<uint8_t> tried(graph.vertex_count(), 0);
  for (size_t v = 0; v < keep.size(); ++v) tried[v] = tried[v] || keep[v];
  for (int attempt = 0; attempt < kPruneAttempts; ++attempt) {
    const std::vector<double> area = tile_areas(graph, *tiling);
    std::vector<uint32_t> count(graph.component_count, 0);
    for (uint32_t s : tiling->sites) ++count[graph.vertex_component[s]];
    uint32_t victim = kNone;
    double victim_area = kSmallTile;
    for (uint32_t t = 0; t < tiling->sites.size(); ++t) {
      const uint32_t c = graph.vertex_component[tiling->sites[t]];
      const double relative = area[t] * count[c] / graph.component_area[c];
      if (!tried[tiling->sites[t]] && relative < victim_area) {
        victim_area = relative;
        victim = t;
      }
    }
    if (victim == kNone) return;
    tried[tiling->sites[victim]] = 1;
    SiteSet fewer;
    fewer.site_of.assign(graph.vertex_count(), kNone);
    for (uint32_t t = 0; t < tiling->sites.size(); ++t) {
      if (t != victim) fewer.add(tiling->sites[t]);
    }
    Result<Tiling> again =
        repair_tiling(graph, target, seed, std::move(fewer), kPruneRepairRounds, false);
    if (!again.is_ok()) continue;
    const bool fewer_sites = again.value().sites.size() < tiling->sites.size();
    const bool same_but_larger =
        again.value().sites.size() == tiling->sites.size() &&
        smallest_relative_area(graph, again.value()) > smallest_relative_area(graph, *tiling);
    if (fewer_sites || same_but_larger) *tiling = std::move(again).value();
  }
}

// A tile away from the input boundary should have its site inside (its base edges meet there);
// the tiles themselves do not depend on where their sites sit, so a site on its tile's boundary
// moves to the tile's interior vertex nearest to it, when the tile has one.
void move_sites_inside(const MeshGraph& graph, Tiling* tiling) {
  const size_t nt = tiling->sites.size();
  std::vector<uint8_t> touches_boundary(nt, 0);
  const HalfedgeConnectivity& he = *graph.adjacency;
  for (uint32_t h = 0; h < he.halfedge_count(); ++h) {
    if (he.is_boundary_halfedge(h)) touches_boundary[tiling->face_tile[h / 3]] = 1;
  }
  auto inside = [&](uint32_t v, uint32_t t) {
    for (uint32_t i = 0; i < graph.fan_size(v); ++i) {
      if (tiling->face_tile[graph.fan_face(v, i)] != t) return false;
    }
    return graph.vertex_used[v] && !graph.boundary_vertex[v];
  };
  std::vector<uint32_t> best(nt, kNone);
  std::vector<double> best_distance(nt, std::numeric_limits<double>::infinity());
  for (uint32_t v = 0; v < graph.vertex_count(); ++v) {
    if (!graph.vertex_used[v]) continue;
    const uint32_t t = tiling->face_tile[graph.fan_face(v, 0)];
    if (touches_boundary[t] || !inside(v, t)) continue;
    const double d = distance(graph.mesh->positions[v], graph.mesh->positions[tiling->sites[t]]);
    if (d < best_distance[t]) {
      best_distance[t] = d;
      best[t] = v;
    }
  }
  for (uint32_t t = 0; t < nt; ++t) {
    if (!touches_boundary[t] && best[t] != kNone && !inside(tiling->sites[t], t))
      tiling->sites[t] = best[t];
  }
}

// Sites placed for `placement_target` base faces, relaxed, repaired, pruned, moved inside.
Result<Tiling> tile_with_sites_for(const MeshGraph& graph, int placement_target,
                                   const TilingOptions& options) {
  SiteSet set;
  set.site_of.assign(graph.vertex_count(), kNone);
  place_initial_sites(graph, placement_target, options, kNone, &set);
  FaceTiles tiles;
  for (int round = 0; round < options.relaxation_rounds; ++round) {
    if (!grow_tiles(graph, set.sites, &tiles).is_ok()) break;
    relax_sites(graph, tiles.tile, &set);
  }
  Result<Tiling> tiling = repair_tiling(graph, placement_target, options.seed, set);
  if (!tiling.is_ok()) return tiling;
  Tiling result = std::move(tiling).value();
  prune_small_tiles(graph, placement_target, options.seed, &result);
  move_sites_inside(graph, &result);
  return result;
}

// What build_voronoi_tiling refuses before tiling (its contract's kInvalidMesh cases).
Status check_tiling_input(const TriMesh& mesh, const HalfedgeConnectivity& adjacency,
                          const MeshGraph& graph) {
  for (uint32_t c = 0; c < graph.component_count; ++c) {
    if (graph.component_faces[c] < kMinComponentFaces) {
      return Status(StatusCode::kInvalidMesh,
                    "component " + std::to_string(c) + " has only " +
                        std::to_string(graph.component_faces[c]) + " faces (at least " +
                        std::to_string(kMinComponentFaces) + " are needed to tile it)");
    }
  }
  // Two boundary loops joined by an interior edge: the tile holding that edge would touch both
  // loops, which no dual triangulation allows (split such edges before tiling).
  for (uint32_t e = 0; e < adjacency.edge_count(); ++e) {
    if (adjacency.is_boundary_edge(e)) continue;
    const uint32_t h = adjacency.edge_halfedge(e);
    const uint32_t u = adjacency.from_vertex(h), w = adjacency.to_vertex(h);
    if (graph.boundary_vertex[u] && graph.boundary_vertex[w] &&
        graph.vertex_loop[u] != graph.vertex_loop[w]) {
      return Status(StatusCode::kInvalidMesh,
                    "boundary loops " + std::to_string(graph.vertex_loop[u]) + " and " +
                        std::to_string(graph.vertex_loop[w]) +
                        " are joined by the interior edge (" + std::to_string(u) + ", " +
                        std::to_string(w) +
                        "): tiling needs an interior vertex between two boundary loops "
                        "(separate_boundary_loops() splits such edges)");
    }
  }
  std::vector<uint8_t> has_interior_vertex(graph.component_count, 0);
  for (uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    if (graph.vertex_used[v] && !graph.boundary_vertex[v])
      has_interior_vertex[graph.vertex_component[v]] = 1;
  }
  for (uint32_t c = 0; c < graph.component_count; ++c) {
    if (!has_interior_vertex[c]) {
      return Status(StatusCode::kInvalidMesh, "component " + std::to_string(c) +
                                                  " has no interior vertex, so no base triangle");
    }
  }
  return Status::ok();
}

// The mesh, adjacency and positions agree (checked before building the graph).
Status check_adjacency(const TriMesh& mesh, const HalfedgeConnectivity& adjacency) {
  if (adjacency.face_count() != mesh.face_count() ||
      adjacency.vertex_count() != mesh.vertex_count()) {
    return Status(StatusCode::kInvalidArgument, "the adjacency was not built from this mesh");
  }
  for (const Vec3& p : mesh.positions) {
    if (!is_finite(p)) return Status(StatusCode::kInvalidMesh, "a vertex position is not finite");
  }
  return Status::ok();
}

}  // namespace

Result<Tiling> build_voronoi_tiling(const TriMesh& mesh, const HalfedgeConnectivity& adjacency,
                                    const TilingOptions& options) {
  if (options.target_base_faces < 0 || options.relaxation_rounds < 0 ||
      !(options.decimation_spacing >= 0)) {
    return Status(StatusCode::kInvalidArgument,
                  "target_base_faces, relaxation_rounds and decimation_spacing must not be "
                  "negative");
  }
  if (mesh.face_count() == 0) return Status(StatusCode::kInvalidMesh, "the mesh has no faces");
  SEMIWAVE_RETURN_IF_ERROR(check_adjacency(mesh, adjacency));
  const MeshGraph graph = build_mesh_graph(mesh, adjacency);
  SEMIWAVE_RETURN_IF_ERROR(check_tiling_input(mesh, adjacency, graph));
  const int target =
      options.target_base_faces > 0
          ? options.target_base_faces
          : std::clamp(static_cast<int>(mesh.face_count()) / kAutomaticFacesPerBaseFace, 1,
                       kAutomaticMaxBaseFaces);

  Result<Tiling> tiling = tile_with_sites_for(graph, target, options);
  // Thin features and handles force sites beyond the placed ones; when that overshoots the
  // target, place fewer and keep whichever result is nearer the target.
  if (tiling.is_ok() && tiling.value().base_triangles.size() > kSizeTolerance * target) {
    const double faces = static_cast<double>(tiling.value().base_triangles.size());
    const int fewer = std::max(1, static_cast<int>(std::lround(target * target / faces)));
    Result<Tiling> again = tile_with_sites_for(graph, fewer, options);
    if (again.is_ok() && std::abs(static_cast<double>(again.value().base_triangles.size()) -
                                  target) < std::abs(faces - target)) {
      tiling = std::move(again);
    }
  }
  return tiling;
}

Result<Tiling> refine_voronoi_tiling(const TriMesh& mesh, const HalfedgeConnectivity& adjacency,
                                     const Tiling& tiling,
                                     const std::vector<std::vector<uint32_t>>& regions,
                                     const TilingOptions& options) {
  if (mesh.face_count() == 0) return Status(StatusCode::kInvalidMesh, "the mesh has no faces");
  SEMIWAVE_RETURN_IF_ERROR(check_adjacency(mesh, adjacency));
  if (tiling.face_tile.size() != mesh.face_count()) {
    return Status(StatusCode::kInvalidArgument, "the tiling is not one of this mesh");
  }
  const MeshGraph graph = build_mesh_graph(mesh, adjacency);
  SEMIWAVE_RETURN_IF_ERROR(check_tiling_input(mesh, adjacency, graph));
  SiteSet set;
  set.site_of.assign(graph.vertex_count(), kNone);
  for (uint32_t s : tiling.sites) {
    if (s >= graph.vertex_count() || set.site_of[s] != kNone) {
      return Status(StatusCode::kInvalidArgument, "the tiling's sites are not distinct vertices");
    }
    set.add(s);
  }
  VertexDistances distances(graph);
  distances.add_sources(set.sites);
  std::vector<uint8_t> added(graph.vertex_count(), 0);
  for (const std::vector<uint32_t>& region : regions) {
    uint32_t best = kNone;
    for (uint32_t v : region) {
      if (v >= graph.vertex_count() || !graph.vertex_used[v]) continue;
      if (best != kNone && distances[v] <= distances[best]) continue;
      if (eligible(graph, set, v, graph.boundary_vertex[v] != 0)) best = v;
    }
    if (best == kNone) continue;
    set.add(best);
    added[best] = 1;
    distances.add_source(best);
  }
  if (set.sites.size() == tiling.sites.size()) return tiling;
  const int target = static_cast<int>(2 * set.sites.size());  // only for fresh starts: none here
  Result<Tiling> repaired =
      repair_tiling(graph, target, options.seed, std::move(set), kMaxRepairRounds, false);
  if (!repaired.is_ok()) return repaired;
  Tiling result = std::move(repaired).value();
  prune_small_tiles(graph, target, options.seed, &result, added);
  move_sites_inside(graph, &result);
  return result;
}

}  // namespace semiwave
