#include "codec/encoder/base_domain/base_domain.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <unordered_map>
#include <utility>

#include "codec/common/halfedge.h"
#include "codec/encoder/base_domain/chart_stretch.h"
#include "codec/encoder/base_domain/cut_mesh.h"
#include "codec/encoder/base_domain/diamond_fit.h"
#include "codec/encoder/base_domain/patch.h"
#include "codec/encoder/base_domain/segment_insertion.h"
#include "codec/encoder/parallel/parallel_for.h"

namespace semiwave {
namespace {

using base_domain::CutMesh;
using base_domain::FaceSet;
using base_domain::kNone;
using base_domain::Patch;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Status internal(const std::string& message) { return Status(StatusCode::kInternal, message); }

// Everything the stages share.
struct Builder {
  const TriMesh& input;
  const BaseDomainOptions& options;
  const Tiling& tiling;
  // The base triangles (the tiling's, until an edge flip changes two of them) and their
  // adjacency; a curve of the cut mesh names its base edge by index in it.
  std::vector<Triangle> base_triangles;
  HalfedgeConnectivity base_adjacency;
  CutMesh mesh;
  std::vector<Vec2> uv;               // scratch: parameter of every cut vertex (current patch)
  std::vector<uint32_t> chain_point;  // per base edge: cut vertex in the middle of its chain
  std::vector<uint32_t> region_seed;  // per base face: one face of its region
  std::vector<uint32_t> sites;        // per base vertex: its cut vertex (see move_site)
  BaseDomain::Stats stats;

  uint32_t base_edge_count() const { return static_cast<uint32_t>(base_adjacency.edge_count()); }
};

// One face of every tile of the cut mesh (kNone for a tile without faces).
std::vector<uint32_t> tile_seeds(const Builder& b) {
  std::vector<uint32_t> seed(b.tiling.sites.size(), kNone);
  for (uint32_t f = 0; f < b.mesh.face_count(); ++f) {
    if (seed[b.mesh.tile[f]] == kNone) seed[b.mesh.tile[f]] = f;
  }
  return seed;
}

// A tile of the cut mesh as a patch, mapped onto the unit circle with the builder's weights.
struct TileMap {
  Patch patch;
  std::vector<Vec2> uv;  // per patch vertex
};
Result<Patch> tile_patch(const Builder& b, uint32_t tile, uint32_t seed) {
  FaceSet set{&CutMesh::tile, tile, kNone};
  auto patch = base_domain::make_patch(b.mesh, base_domain::collect_faces(b.mesh, set, {seed}),
                                       "a Voronoi tile");
  if (!patch.is_ok()) {
    return internal("tile " + std::to_string(tile) + ": " + patch.status().message());
  }
  return patch;
}
// Reads the builder only (safe on several threads); its re-solves are counted in *fallbacks.
Result<TileMap> map_tile(const Builder& b, uint32_t tile, uint32_t seed, size_t* fallbacks) {
  auto patch = tile_patch(b, tile, seed);
  if (!patch.is_ok()) return patch.status();
  const base_domain::PatchMapOptions map_options{b.options.weights};
  auto uv = base_domain::map_patch(patch.value(), {}, {}, map_options, fallbacks);
  if (!uv.is_ok()) return internal("tile " + std::to_string(tile) + ": " + uv.status().message());
  return TileMap{std::move(patch).value(), std::move(uv).value()};
}

bool same_patch(const Patch& a, const Patch& b) {
  return a.faces == b.faces && a.vertices == b.vertices && a.triangles == b.triangles &&
         a.loop == b.loop &&
         std::equal(
             a.positions.begin(), a.positions.end(), b.positions.begin(), b.positions.end(),
             [](const Vec3& p, const Vec3& q) { return p.x == q.x && p.y == q.y && p.z == q.z; });
}

// The circle maps of `tiles`, computed on the builder's threads (the solves are the cost).
// maps[i] and fallbacks[i] belong to tiles[i].
Status map_tiles(const Builder& b, const std::vector<uint32_t>& tiles,
                 const std::vector<uint32_t>& tile_seed, std::vector<TileMap>* maps,
                 std::vector<size_t>* fallbacks) {
  maps->assign(tiles.size(), {});
  fallbacks->assign(tiles.size(), 0);
  return parallel::parallel_for(
      tiles.size(), b.options.parallel.threads,
      [&](size_t i) -> Status {
        Result<TileMap> mapped = map_tile(b, tiles[i], tile_seed[tiles[i]], &(*fallbacks)[i]);
        if (!mapped.is_ok()) return mapped.status();
        (*maps)[i] = std::move(mapped).value();
        return Status::ok();
      },
      b.options.parallel.progress_for("tiles"));
}

// A tile away from the input boundary needs its site inside, where all its curves can meet; the
// tiling only promises that the site is a vertex of the tile. Such a site on the tile's boundary
// moves to the interior input vertex nearest the centre of the tile's circle map (if the tile has
// none, the site stays and becomes the chain point of the chains it lies on).
Status move_boundary_sites(Builder& b) {
  const uint32_t tiles = static_cast<uint32_t>(b.tiling.sites.size());
  const std::vector<uint32_t> tile_seed = tile_seeds(b);
  std::vector<uint8_t> on_tile_boundary(b.mesh.vertex_count(), 0);
  std::vector<uint8_t> tile_on_input_boundary(tiles, 0);
  for (uint32_t h = 0; h < 3 * b.mesh.face_count(); ++h) {
    const uint32_t t = b.mesh.twin[h];
    if (t == kNone) tile_on_input_boundary[b.mesh.tile[h / 3]] = 1;
    if (t == kNone || b.mesh.tile[t / 3] != b.mesh.tile[h / 3]) {
      on_tile_boundary[b.mesh.from(h)] = on_tile_boundary[b.mesh.to(h)] = 1;
    }
  }
  std::vector<uint32_t> moving;
  for (uint32_t tile = 0; tile < tiles; ++tile) {
    if (!tile_on_input_boundary[tile] && on_tile_boundary[b.sites[tile]]) moving.push_back(tile);
  }
  std::vector<TileMap> maps;
  std::vector<size_t> fallbacks;
  SEMIWAVE_RETURN_IF_ERROR(map_tiles(b, moving, tile_seed, &maps, &fallbacks));
  for (size_t m = 0; m < moving.size(); ++m) {
    const uint32_t tile = moving[m];
    b.stats.param_fallbacks += fallbacks[m];
    const Patch& p = maps[m].patch;
    const std::vector<Vec2>& uv = maps[m].uv;
    uint32_t best = kNone;
    for (uint32_t i = 0; i < p.vertices.size(); ++i) {
      if (on_tile_boundary[p.vertices[i]]) continue;
      if (best == kNone || norm(uv[i]) < norm(uv[best])) best = i;
    }
    if (best != kNone) {
      b.sites[tile] = p.vertices[best];
      ++b.stats.moved_sites;
    }
  }
  return Status::ok();
}

// Finds the chain of input edges shared by each pair of tiles of a base edge and splits off its
// middle vertex (by arclength) as the meeting point of the two segments of that edge's curve.
Status find_chain_points(Builder& b) {
  const CutMesh& mesh = b.mesh;
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> edge_of_pair;
  for (uint32_t e = 0; e < b.base_edge_count(); ++e) {
    const uint32_t h = b.base_adjacency.edge_halfedge(e);
    uint32_t x = b.base_adjacency.from_vertex(h), y = b.base_adjacency.to_vertex(h);
    edge_of_pair[{std::min(x, y), std::max(x, y)}] = e;
  }
  // Chain edges of each base edge, as (vertex, vertex) pairs.
  std::vector<std::vector<std::pair<uint32_t, uint32_t>>> chain(b.base_edge_count());
  for (uint32_t h = 0; h < 3 * mesh.face_count(); ++h) {
    const uint32_t t = mesh.twin[h];
    if (t == kNone || t < h) continue;
    const uint32_t x = mesh.tile[h / 3], y = mesh.tile[t / 3];
    if (x == y) continue;
    auto it = edge_of_pair.find({std::min(x, y), std::max(x, y)});
    if (it == edge_of_pair.end()) {
      return internal("tiles " + std::to_string(x) + " and " + std::to_string(y) +
                      " share a boundary but no base edge");
    }
    chain[it->second].emplace_back(mesh.from(h), mesh.to(h));
  }
  b.chain_point.assign(b.base_edge_count(), kNone);
  for (uint32_t e = 0; e < b.base_edge_count(); ++e) {
    if (b.base_adjacency.is_boundary_edge(e)) continue;  // its curve runs along the boundary
    const auto& edges = chain[e];
    if (edges.empty()) return internal("base edge " + std::to_string(e) + " has no tile chain");
    std::unordered_map<uint32_t, std::vector<uint32_t>> next;
    for (auto [u, v] : edges) {
      next[u].push_back(v);
      next[v].push_back(u);
    }
    uint32_t start = kNone;
    for (auto& [v, n] : next) {
      if (n.size() > 2)
        return internal("tile chain of base edge " + std::to_string(e) + " branches");
      if (n.size() == 1 && (start == kNone || v < start)) start = v;
    }
    if (start == kNone)
      return internal("tile chain of base edge " + std::to_string(e) + " is closed");
    std::vector<uint32_t> path{start};
    uint32_t prev = kNone, cur = start;
    while (path.size() <= edges.size()) {
      uint32_t nxt = kNone;
      for (uint32_t w : next[cur]) {
        if (w != prev) nxt = w;
      }
      if (nxt == kNone) break;
      path.push_back(nxt);
      prev = cur;
      cur = nxt;
    }
    if (path.size() != edges.size() + 1) {
      return internal("tile chain of base edge " + std::to_string(e) + " is not one path");
    }
    std::vector<double> arc(path.size(), 0.0);
    for (size_t i = 1; i < path.size(); ++i) {
      arc[i] = arc[i - 1] + distance(mesh.positions[path[i - 1]], mesh.positions[path[i]]);
    }
    // A site left on its tile's boundary (a tile with no interior vertex) that lies on this chain
    // is the chain point itself: the curve is then only the other tile's segment.
    const uint32_t x = b.base_adjacency.from_vertex(b.base_adjacency.edge_halfedge(e));
    const uint32_t y = b.base_adjacency.to_vertex(b.base_adjacency.edge_halfedge(e));
    auto is_site = [&](uint32_t v) { return v == b.sites[x] || v == b.sites[y]; };
    if (std::find(path.begin(), path.end(), b.sites[x]) != path.end()) {
      b.chain_point[e] = b.sites[x];
      continue;
    }
    if (std::find(path.begin(), path.end(), b.sites[y]) != path.end()) {
      b.chain_point[e] = b.sites[y];
      continue;
    }
    // The interior chain vertex nearest to half the arclength, or the middle of a chain edge
    // when there is none near.
    const double half = 0.5 * arc.back();
    size_t best = SIZE_MAX;
    for (size_t i = 1; i + 1 < path.size(); ++i) {
      if (is_site(path[i])) continue;
      if (best == SIZE_MAX || std::abs(arc[i] - half) < std::abs(arc[best] - half)) best = i;
    }
    // The chain edge holding the half-arclength point.
    size_t middle_edge = 0;
    while (middle_edge + 2 < path.size() && arc[middle_edge + 1] < half) ++middle_edge;
    const double edge_length = arc[middle_edge + 1] - arc[middle_edge];
    if (best == SIZE_MAX || std::abs(arc[best] - half) > edge_length) {
      const uint32_t h =
          base_domain::find_halfedge(b.mesh, path[middle_edge], path[middle_edge + 1]);
      const uint32_t hr =
          base_domain::find_halfedge(b.mesh, path[middle_edge + 1], path[middle_edge]);
      if (h == kNone && hr == kNone) return internal("tile chain edge not found");
      b.chain_point[e] = base_domain::split_edge(b.mesh, h != kNone ? h : hr, 0.5);
      continue;
    }
    b.chain_point[e] = path[best];
  }
  return Status::ok();
}

// Cuts every tile along straight segments (in its circle parameterization) from its site to the
// chain points of its interior base edges, then labels every cut face with its base face.
Status cut_initial_curves(Builder& b) {
  const uint32_t tiles = static_cast<uint32_t>(b.tiling.sites.size());
  const std::vector<uint32_t> tile_seed = tile_seeds(b);
  std::vector<uint8_t> locked;
  // Every tile's map first, on the builder's threads. Cutting a tile changes only its own
  // faces, so a tile's patch is normally as it was; one that changed is mapped again here.
  std::vector<uint32_t> all_tiles(tiles);
  for (uint32_t tile = 0; tile < tiles; ++tile) all_tiles[tile] = tile;
  std::vector<TileMap> maps;
  std::vector<size_t> fallbacks;
  SEMIWAVE_RETURN_IF_ERROR(map_tiles(b, all_tiles, tile_seed, &maps, &fallbacks));
  for (uint32_t tile = 0; tile < tiles; ++tile) {
    Result<Patch> now = tile_patch(b, tile, tile_seed[tile]);
    if (!now.is_ok()) return now.status();
    if (!same_patch(now.value(), maps[tile].patch)) {
      fallbacks[tile] = 0;
      Result<TileMap> mapped = map_tile(b, tile, tile_seed[tile], &fallbacks[tile]);
      if (!mapped.is_ok()) return mapped.status();
      maps[tile] = std::move(mapped).value();
    }
    b.stats.param_fallbacks += fallbacks[tile];
    const TileMap mapped = std::move(maps[tile]);
    const Patch& p = mapped.patch;
    const std::vector<Vec2>& uv = mapped.uv;
    b.uv.resize(b.mesh.vertex_count());
    locked.assign(b.mesh.vertex_count(), 0);
    for (size_t i = 0; i < p.vertices.size(); ++i) b.uv[p.vertices[i]] = uv[i];
    for (uint32_t l : p.loop) locked[p.vertices[l]] = 1;
    // Interior base edges at this base vertex.
    const uint32_t site = b.sites[tile];
    const FaceSet set{&CutMesh::tile, tile, kNone};
    // The chain points the site's segments go to (each interior edge is met twice: in both
    // faces at this vertex). Their directions form the fan each segment keeps clear of.
    std::vector<uint32_t> targets;
    for (uint32_t h : b.base_adjacency.outgoing_halfedges(tile)) {
      for (uint32_t he : {h, HalfedgeConnectivity::prev(h)}) {
        const uint32_t e = b.base_adjacency.edge(he);
        if (b.base_adjacency.is_boundary_edge(e) || b.chain_point[e] == site) continue;
        if (std::find(targets.begin(), targets.end(), b.chain_point[e]) == targets.end()) {
          targets.push_back(b.chain_point[e]);
        }
      }
    }
    for (uint32_t h : b.base_adjacency.outgoing_halfedges(tile)) {
      for (uint32_t he : {h, HalfedgeConnectivity::prev(h)}) {
        // Both edges of the face at this vertex; each interior edge is met twice, cut once.
        const uint32_t e = b.base_adjacency.edge(he);
        if (b.base_adjacency.is_boundary_edge(e)) continue;
        const uint32_t target = b.chain_point[e];
        if (target == site) continue;  // the site is on this chain: the other tile's segment
        if (locked.size() > target && locked[target] == 2) continue;  // cut from the other face
        base_domain::SegmentOptions so;
        for (uint32_t other : targets) {
          if (other != target) so.fan.push_back(b.uv[other] - b.uv[site]);
        }
        std::vector<uint32_t> path;
        locked.resize(b.mesh.vertex_count(), 0);
        locked[target] = 0;  // the target itself is reachable
        Status s = base_domain::insert_segment(b.mesh, b.uv, site, target, set, so, locked, &path);
        if (!s.is_ok())
          return internal("initial curve of base edge " + std::to_string(e) + " in tile " +
                          std::to_string(tile) + ": " + s.message());
        locked[target] = 2;
        SEMIWAVE_RETURN_IF_ERROR(base_domain::mark_path(b.mesh, path, e));
      }
    }
  }
  // Regions: the pieces between the curves, each named by the three sites on it.
  std::map<std::array<uint32_t, 3>, uint32_t> face_of_sites;
  for (uint32_t t = 0; t < b.base_triangles.size(); ++t) {
    std::array<uint32_t, 3> key = b.base_triangles[t];
    std::sort(key.begin(), key.end());
    if (!face_of_sites.emplace(key, t).second) {
      return internal("base faces " + std::to_string(face_of_sites[key]) + " and " +
                      std::to_string(t) + " have the same three vertices");
    }
  }
  std::unordered_map<uint32_t, uint32_t> base_vertex_of;
  for (uint32_t v = 0; v < b.sites.size(); ++v) base_vertex_of[b.sites[v]] = v;
  b.mesh.region.assign(b.mesh.face_count(), kNone);
  b.region_seed.assign(b.base_triangles.size(), kNone);
  FaceSet unlabeled{&CutMesh::region, kNone, kNone};
  const uint32_t kPending = kNone - 1;
  for (uint32_t seed = 0; seed < b.mesh.face_count(); ++seed) {
    if (b.mesh.region[seed] != kNone) continue;
    const std::vector<uint32_t> faces = base_domain::collect_faces(b.mesh, unlabeled, {seed});
    std::vector<uint32_t> corners;
    for (uint32_t f : faces) {
      b.mesh.region[f] = kPending;
      for (uint32_t v : b.mesh.triangles[f]) {
        auto it = base_vertex_of.find(v);
        if (it != base_vertex_of.end() &&
            std::find(corners.begin(), corners.end(), it->second) == corners.end()) {
          corners.push_back(it->second);
        }
      }
    }
    auto where = [&] {
      return " (input face " + std::to_string(b.mesh.input_face[seed]) + ", " +
             std::to_string(faces.size()) + " cut faces)";
    };
    if (corners.size() != 3) {
      return internal("a region between the curves touches " + std::to_string(corners.size()) +
                      " sites instead of 3" + where());
    }
    std::array<uint32_t, 3> key = {corners[0], corners[1], corners[2]};
    std::sort(key.begin(), key.end());
    auto it = face_of_sites.find(key);
    if (it == face_of_sites.end())
      return internal("a region's three sites are no base face" + where());
    const uint32_t t = it->second;
    if (b.region_seed[t] != kNone) {
      return internal("base face " + std::to_string(t) + " has two regions" + where());
    }
    b.region_seed[t] = seed;
    for (uint32_t f : faces) b.mesh.region[f] = t;
  }
  for (uint32_t t = 0; t < b.region_seed.size(); ++t) {
    if (b.region_seed[t] == kNone)
      return internal("base face " + std::to_string(t) + " has no region");
  }
  return Status::ok();
}

// The square map of a base edge's diamond made ahead of its turn: the patch built from the cut
// mesh on the straightening's thread (its dividing edges split there), its map solved by a
// worker (or by that thread, if it gets there first), used at the edge's turn if the diamond is
// unchanged by then. A diamond that cannot be prepared (degenerate) is mapped at its turn.
struct DiamondMap {
  bool computed = false;  // tried (a diamond that could not be mapped ahead maps at its turn)
  bool direct = false;    // patch, corners and the record below are there; uv once solved
  Patch patch;
  std::vector<uint32_t> corners;
  Result<std::vector<Vec2>> uv = std::vector<Vec2>{};
  size_t fallbacks = 0;
  // What collect_faces and make_patch read of the cut mesh, as it was: the region seeds,
  // per patch face its region and per halfedge its twin, curve and the twin face's region.
  std::array<uint32_t, 2> seeds{};
  std::vector<uint32_t> region, twin, curve, twin_region;
};

// A direct map's record of the cut mesh around its diamond.
void record_diamond(const Builder& b, uint32_t t1, uint32_t t2, DiamondMap* d) {
  d->seeds = {b.region_seed[t1], b.region_seed[t2]};
  for (uint32_t f : d->patch.faces) {
    d->region.push_back(b.mesh.region[f]);
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t t = b.mesh.twin[3 * f + k];
      d->twin.push_back(t);
      d->curve.push_back(b.mesh.curve[3 * f + k]);
      d->twin_region.push_back(t == kNone ? kNone : b.mesh.region[t / 3]);
    }
  }
}

// Whether the cut mesh still reads as it did when the direct map `d` of base edge e's diamond
// was made, so that collect_faces and make_patch would build the same patch from it (every face
// they reach is reached through the recorded halfedges, and the patch is made of the recorded
// triangles and positions) and split_dividing_edges would still find no edge to split. Beyond a
// halfedge on another edge's curve neither looks (collect_faces does not cross it, and
// dividing_edges skips a twin outside the patch), so the faces there may have changed: they do
// when a neighbouring diamond is straightened.
bool diamond_unchanged(const Builder& b, uint32_t e, uint32_t t1, uint32_t t2,
                       const DiamondMap& d) {
  if (d.seeds[0] != b.region_seed[t1] || d.seeds[1] != b.region_seed[t2]) return false;
  const Patch& p = d.patch;
  for (uint32_t s : d.seeds) {  // a seed outside the patch (none expected) is not checked here
    if (s != kNone && !std::binary_search(p.faces.begin(), p.faces.end(), s)) return false;
  }
  const auto outside = [&p](uint32_t twin) {
    return twin == kNone || !std::binary_search(p.faces.begin(), p.faces.end(), twin / 3);
  };
  for (size_t i = 0; i < p.faces.size(); ++i) {
    const uint32_t f = p.faces[i];
    if (f >= b.mesh.face_count() || b.mesh.region[f] != d.region[i]) return false;
    for (uint32_t k = 0; k < 3; ++k) {
      const size_t j = 3 * i + k;
      const uint32_t t = b.mesh.twin[3 * f + k], c = b.mesh.curve[3 * f + k];
      if (b.mesh.triangles[f][k] != p.vertices[p.triangles[i][k]] || c != d.curve[j]) {
        return false;
      }
      if (c != kNone && c != e && outside(t) && outside(d.twin[j])) continue;
      if (t != d.twin[j] || (t == kNone ? kNone : b.mesh.region[t / 3]) != d.twin_region[j]) {
        return false;
      }
    }
  }
  for (size_t v = 0; v < p.vertices.size(); ++v) {
    const Vec3& a = b.mesh.positions[p.vertices[v]];
    const Vec3& q = p.positions[v];
    if (!(a.x == q.x && a.y == q.y && a.z == q.z)) return false;
  }
  return true;
}

const std::vector<Vec2>& diamond_square() {
  static const std::vector<Vec2> square = {{0, 0}, {0.5, -0.5}, {1, 0}, {0.5, 0.5}};
  return square;
}

std::vector<uint32_t> diamond_sites(const Builder& b, uint32_t e) {
  const HalfedgeConnectivity& ba = b.base_adjacency;
  const uint32_t h = ba.edge_halfedge(e), ht = ba.twin(h);
  const uint32_t A = ba.from_vertex(h), B = ba.to_vertex(h);
  const uint32_t C = ba.to_vertex(HalfedgeConnectivity::next(h));
  const uint32_t D = ba.to_vertex(HalfedgeConnectivity::next(ht));
  return {b.sites[A], b.sites[D], b.sites[B], b.sites[C]};
}

// The patch of base faces t1 and t2, the diamond of interior base edge e (its curve crossable).
Result<Patch> diamond_patch(const Builder& b, uint32_t e, uint32_t t1, uint32_t t2) {
  FaceSet set{&CutMesh::region, t1, t2};
  return base_domain::make_patch(
      b.mesh, base_domain::collect_faces(b.mesh, set, {b.region_seed[t1], b.region_seed[t2]}, e),
      "a base edge's diamond");
}

// The patch of base faces t1 and t2, the diamond of interior base edge e, with the input edges
// that would divide it split (its map needs them split); false when it is degenerate or still
// divided after one split.
bool split_diamond_patch(Builder& b, uint32_t e, uint32_t t1, uint32_t t2,
                         const std::vector<uint32_t>& sites, Patch* p) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    auto patch = diamond_patch(b, e, t1, t2);
    if (!patch.is_ok()) return false;
    *p = std::move(patch.value());
    if (base_domain::corner_positions(*p, sites).empty()) return false;
    if (base_domain::split_dividing_edges(b.mesh, *p, sites) == 0) return true;
  }
  return false;
}

// What straighten_edge does before inserting the segment (the diamond's patch, its dividing
// edges split), ahead of its turn: changes the cut mesh inside the diamond only, so on the
// thread that changes it, once the diamond is final.
DiamondMap prepare_diamond(Builder& b, uint32_t e) {
  DiamondMap out;
  out.computed = true;
  const HalfedgeConnectivity& ba = b.base_adjacency;
  const uint32_t h = ba.edge_halfedge(e), ht = ba.twin(h);
  const uint32_t t1 = h / 3, t2 = ht / 3;
  const std::vector<uint32_t> sites = diamond_sites(b, e);
  if (t1 == t2 || !split_diamond_patch(b, e, t1, t2, sites, &out.patch)) {
    out.patch = Patch{};
    return out;
  }
  out.corners = sites;
  out.direct = true;
  record_diamond(b, t1, t2, &out);
  return out;
}

// The square map of a prepared diamond; reads only the diamond and the builder's options.
void solve_diamond(const Builder& b, DiamondMap* d) {
  const base_domain::PatchMapOptions map_options{b.options.weights};
  d->uv =
      base_domain::map_patch(d->patch, d->corners, diamond_square(), map_options, &d->fallbacks);
}

// Solves prepared diamonds on worker threads while the straightening goes on: push(i) after
// maps[i] is prepared; take(i) at i's turn solves it on the caller's thread unless a worker has
// started it (then waits for it). Each map is solved once, by whoever claims it, from the
// prepared diamond alone, so the maps do not depend on the threads.
class DiamondSolver {
 public:
  DiamondSolver(const Builder& b, std::vector<DiamondMap>* maps, int workers)
      : b_(b), maps_(*maps), state_(maps->size()) {
    for (auto& s : state_) s.store(kIdle, std::memory_order_relaxed);
    for (int w = 0; w < workers; ++w) {
      try {
        pool_.emplace_back([this] { work(); });
      } catch (...) {  // no thread to be had: the caller solves the rest at their turns
        break;
      }
    }
  }
  ~DiamondSolver() {
    {
      std::lock_guard<std::mutex> guard(lock_);
      stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : pool_) t.join();
  }
  DiamondSolver(const DiamondSolver&) = delete;
  DiamondSolver& operator=(const DiamondSolver&) = delete;

  void push(uint32_t e) {
    state_[e].store(kQueued, std::memory_order_relaxed);
    if (pool_.empty()) return;
    {
      std::lock_guard<std::mutex> guard(lock_);
      queue_.push_back(e);
    }
    wake_.notify_one();
  }

  void take(uint32_t e) {
    if (claim(e)) {
      solve_diamond(b_, &maps_[e]);
      state_[e].store(kSolved, std::memory_order_release);
      return;
    }
    std::unique_lock<std::mutex> guard(lock_);
    done_.wait(guard, [&] { return state_[e].load(std::memory_order_acquire) == kSolved; });
  }

 private:
  enum : int { kIdle, kQueued, kSolving, kSolved };

  bool claim(uint32_t e) {
    int queued = kQueued;
    return state_[e].compare_exchange_strong(queued, kSolving, std::memory_order_acq_rel);
  }

  void work() {
    for (;;) {
      uint32_t e = 0;
      {
        std::unique_lock<std::mutex> guard(lock_);
        wake_.wait(guard, [&] { return stop_ || !queue_.empty(); });
        if (stop_) return;
        // The latest pushed: the farthest from the caller's turn, which claims from the front.
        e = queue_.back();
        queue_.pop_back();
      }
      if (!claim(e)) continue;  // the caller got there first
      solve_diamond(b_, &maps_[e]);
      {
        std::lock_guard<std::mutex> guard(lock_);
        state_[e].store(kSolved, std::memory_order_release);
      }
      done_.notify_all();
    }
  }

  const Builder& b_;
  std::vector<DiamondMap>& maps_;
  std::vector<std::atomic<int>> state_;
  std::mutex lock_;
  std::condition_variable wake_, done_;
  std::deque<uint32_t> queue_;
  bool stop_ = false;
  std::vector<std::thread> pool_;
};

// The patch of base faces t1 and t2 (the diamond of interior base edge e) and its map onto the
// square with corners `sites` (A, D, B, C); false when the diamond is degenerate.
bool map_diamond(Builder& b, uint32_t e, uint32_t t1, uint32_t t2,
                 const std::vector<uint32_t>& sites, Patch* p, std::vector<Vec2>* uv) {
  if (!split_diamond_patch(b, e, t1, t2, sites, p)) return false;
  base_domain::PatchMapOptions map_options{b.options.weights};
  auto map =
      base_domain::map_patch(*p, sites, diamond_square(), map_options, &b.stats.param_fallbacks);
  if (!map.is_ok()) return false;
  *uv = std::move(map).value();
  return true;
}

// Draws base edge e's curve anew as the straight segment from -> to in the diamond's map (p,
// uv; the diamond of base faces t1 and t2), drops its old curve, and relabels the diamond:
// t1 the side left of from -> to, t2 the other. False when the segment cannot be inserted.
bool redraw_diagonal(Builder& b, uint32_t e, uint32_t t1, uint32_t t2, const Patch& p,
                     const std::vector<Vec2>& uv, uint32_t from, uint32_t to) {
  FaceSet set{&CutMesh::region, t1, t2};
  b.uv.resize(b.mesh.vertex_count());
  std::vector<uint8_t> locked(b.mesh.vertex_count(), 0);
  for (size_t i = 0; i < p.vertices.size(); ++i) b.uv[p.vertices[i]] = uv[i];
  for (uint32_t l : p.loop) locked[p.vertices[l]] = 1;
  locked[to] = 0;
  const uint32_t faces_before = static_cast<uint32_t>(b.mesh.face_count());
  base_domain::SegmentOptions so;
  so.crossable_curve = e;
  std::vector<uint32_t> path;
  if (!base_domain::insert_segment(b.mesh, b.uv, from, to, set, so, locked, &path).is_ok()) {
    return false;
  }
  // Drop the old curve, mark the new one, relabel.
  std::vector<uint32_t> faces = p.faces;
  for (uint32_t f = faces_before; f < b.mesh.face_count(); ++f) faces.push_back(f);
  for (uint32_t f : faces) {
    for (uint32_t k = 0; k < 3; ++k) {
      if (b.mesh.curve[3 * f + k] == e) b.mesh.curve[3 * f + k] = kNone;
    }
  }
  if (!base_domain::mark_path(b.mesh, path, e).is_ok()) return false;
  const uint32_t first = base_domain::find_halfedge(b.mesh, path[0], path[1]);
  if (first == kNone) return false;
  const uint32_t left_seed = first / 3;
  for (uint32_t f : faces) b.mesh.region[f] = t2;
  FaceSet in_diamond{&CutMesh::region, t2, kNone};
  const std::vector<uint32_t> left = base_domain::collect_faces(b.mesh, in_diamond, {left_seed});
  for (uint32_t f : left) b.mesh.region[f] = t1;
  b.region_seed[t1] = left_seed;
  b.region_seed[t2] = kNone;
  for (uint32_t f : faces) {
    if (b.mesh.region[f] == t2) {
      b.region_seed[t2] = f;
      break;
    }
  }
  return b.region_seed[t2] != kNone;
}

// Redraws interior base edge e as the diagonal A -> B of its diamond A, D, B, C mapped onto a
// square. Returns false (leaving the edge as it was) when the diamond is degenerate or the
// segment cannot be inserted. `ahead` (may be null): the diamond's map computed earlier.
bool straighten_edge(Builder& b, uint32_t e, const DiamondMap* ahead) {
  const HalfedgeConnectivity& ba = b.base_adjacency;
  const uint32_t h = ba.edge_halfedge(e), ht = ba.twin(h);
  const uint32_t t1 = h / 3, t2 = ht / 3;
  const uint32_t A = ba.from_vertex(h), B = ba.to_vertex(h);
  const uint32_t C = ba.to_vertex(HalfedgeConnectivity::next(h));
  const uint32_t D = ba.to_vertex(HalfedgeConnectivity::next(ht));
  if (t1 == t2 || C == D) return false;
  const std::vector<uint32_t> sites = {b.sites[A], b.sites[D], b.sites[B], b.sites[C]};
  // A direct map ahead of an unchanged diamond: its patch is the one map_diamond builds.
  const bool reuse =
      ahead && ahead->direct && ahead->corners == sites && diamond_unchanged(b, e, t1, t2, *ahead);
  Patch p;
  std::vector<Vec2> uv;
  if (reuse) {
    p = ahead->patch;
    if (!ahead->uv.is_ok()) return false;
    uv = ahead->uv.value();
    b.stats.param_fallbacks += ahead->fallbacks;
  } else if (!map_diamond(b, e, t1, t2, sites, &p, &uv)) {
    return false;
  }
  // t1 = (A, B, C) lies left of A -> B.
  return redraw_diagonal(b, e, t1, t2, p, uv, sites[0], sites[2]);
}

// Whether interior base edge e borders a base face marked in `faces`.
bool of_faces(const HalfedgeConnectivity& ba, uint32_t e, const std::vector<uint8_t>& faces) {
  const uint32_t h = ba.edge_halfedge(e);
  return faces[h / 3] || faces[ba.twin(h) / 3];
}

// The order the straightening takes interior base edges in. Each edge redraws the curves of its
// two base faces, so the edges of a face must go in index order, but edges of different faces
// commute: an edge goes at its depth, one more than the deepest earlier edge (in index order) of
// either of its faces, and the edges of one depth, which share no face, go in index order. The
// curves come out as in index order (only the cut mesh's numbering of new vertices and faces
// differs), while a whole depth can be mapped ahead at once (in index order, consecutive edges
// mostly share a face and wait for each other). With `faces` (per base face), only the edges of
// the faces marked.
std::vector<uint32_t> straightening_order(const HalfedgeConnectivity& ba,
                                          const std::vector<uint8_t>* faces) {
  std::vector<std::pair<uint32_t, uint32_t>> by_depth;   // (depth, edge)
  std::vector<uint32_t> face_depth(ba.face_count(), 0);  // deepest edge of the face so far
  for (uint32_t e = 0; e < ba.edge_count(); ++e) {
    if (ba.is_boundary_edge(e) || (faces && !of_faces(ba, e, *faces))) continue;
    const uint32_t h = ba.edge_halfedge(e);
    const uint32_t t1 = h / 3, t2 = ba.twin(h) / 3;
    const uint32_t depth = std::max(face_depth[t1], face_depth[t2]) + 1;
    face_depth[t1] = face_depth[t2] = depth;
    by_depth.emplace_back(depth, e);
  }
  std::sort(by_depth.begin(), by_depth.end());
  std::vector<uint32_t> order;
  order.reserve(by_depth.size());
  for (const auto& [depth, e] : by_depth) order.push_back(e);
  return order;
}

// The edges go one by one in straightening_order, and with more than one thread their diamonds'
// maps, the cost, are solved ahead by workers: an edge's diamond is prepared once every edge
// before it in the order that shares one of its two faces has gone (it is then as it will be at
// its turn; straighten_edge checks that and maps again if not), and its map solved while the
// edges before it go.
Status straighten(Builder& b, const std::vector<uint8_t>* faces = nullptr) {
  const parallel::ItemProgress progress = b.options.parallel.progress_for("edges");
  const HalfedgeConnectivity& ba = b.base_adjacency;
  const std::vector<uint32_t> order = straightening_order(ba, faces);
  const auto count = static_cast<uint32_t>(order.size());
  // Per position in the order: the last earlier position whose edge shares a face (kNone: none).
  std::vector<uint32_t> last_of_face(ba.face_count(), kNone), previous(count, kNone);
  for (uint32_t i = 0; i < count; ++i) {
    const uint32_t h = ba.edge_halfedge(order[i]);
    for (uint32_t t : {h / 3, ba.twin(h) / 3}) {
      if (last_of_face[t] != kNone && (previous[i] == kNone || last_of_face[t] > previous[i])) {
        previous[i] = last_of_face[t];
      }
      last_of_face[t] = i;
    }
  }
  constexpr uint32_t kLookahead = 256;  // edges prepared ahead at most (memory)
  const int workers = parallel::resolve_threads(b.options.parallel.threads, count) - 1;
  for (int pass = 0; pass < b.options.straightening_passes; ++pass) {
    std::vector<DiamondMap> maps(count);      // per position
    DiamondSolver solver(b, &maps, workers);  // joined before maps go
    for (uint32_t i = 0; i < count; ++i) {
      if (progress) progress(i + 1, count);
      // Later diamonds whose earlier neighbours have all gone: prepared now, solved ahead. The
      // edge itself, if not prepared yet, goes as with one thread (nothing to overlap).
      for (uint32_t j = i + 1; j < count && j < i + kLookahead; ++j) {
        if (maps[j].computed || (previous[j] != kNone && previous[j] >= i)) continue;
        maps[j] = prepare_diamond(b, order[j]);
        if (maps[j].direct) solver.push(j);
      }
      if (maps[i].direct) solver.take(i);
      if (straighten_edge(b, order[i], maps[i].direct ? &maps[i] : nullptr)) {
        ++b.stats.straightened_edges;
      } else {
        ++b.stats.straightening_skipped;
      }
      if (maps[i].direct) maps[i] = DiamondMap{};  // free its patch (solved: no worker has it)
    }
  }
  return Status::ok();
}

// Whether base vertices u and v share an edge.
bool base_connected(const HalfedgeConnectivity& ba, uint32_t u, uint32_t v) {
  for (uint32_t h : ba.outgoing_halfedges(u)) {
    if (ba.to_vertex(h) == v) return true;
  }
  for (uint32_t h : ba.outgoing_halfedges(v)) {
    if (ba.to_vertex(h) == u) return true;
  }
  return false;
}

std::pair<uint32_t, uint32_t> edge_key(uint32_t u, uint32_t v) {
  return {std::min(u, v), std::max(u, v)};
}

// Flips the interior base edges whose other diagonal lets the flat base triangles fit the
// surface much better: diamond_fit (the squared distance of the diamond's surface points to its
// two flat triangles) below flip_ratio of the current diagonal's, by at least flip_least_gain
// times the mean diamond's misfit (a flip where the surface is nearly flat either way buys
// level 0 nothing and costs the base's regularity). Largest gains first, each in its
// straightened diamond's square map: the curve is redrawn as the segment D -> C, and base faces
// t1, t2 become (A, D, C) and (D, B, C); a diamond sharing a face with one flipped before it
// waits for the next pass (FidelityOptions::flip_passes). A flip keeps the base a manifold
// without repeated edges (C and D not yet connected, A and B interior and keeping valence 3 or
// more). Then the adjacency is rebuilt and the cut mesh's curves renumbered. *flipped: per base
// face, whether a flip changed it.
// Each pass after the first refits only the diamonds the last one changed: `fits` keeps, per
// base edge, its diamond's fit from the pass before, valid while neither of its faces was
// flipped or lost a curve to the straightening after it (a diamond's patch and corners depend
// on its two faces' curves alone).
struct FlipFits {
  enum State : uint8_t { kUnknown, kUnfittable, kFitted };  // kUnfittable: no patch with corners
  std::vector<uint8_t> state;                               // per base edge
  std::vector<base_domain::DiamondFit> fit;
};

Status flip_edges(Builder& b, std::vector<uint8_t>* flipped, FlipFits* fits) {
  const HalfedgeConnectivity& ba = b.base_adjacency;
  const uint32_t edges = b.base_edge_count();
  flipped->assign(b.base_triangles.size(), 0);
  std::vector<std::pair<uint32_t, uint32_t>> ends(edges);  // per edge, its vertices after the pass
  for (uint32_t e = 0; e < edges; ++e) {
    const uint32_t h = ba.edge_halfedge(e);
    ends[e] = edge_key(ba.from_vertex(h), ba.to_vertex(h));
  }
  std::vector<uint32_t> valence(b.sites.size());  // as the flips so far leave it
  for (uint32_t v = 0; v < valence.size(); ++v) valence[v] = ba.valence(v);
  // Interior edge e's diamond: its faces and corners; false for an edge a flip must not touch
  // (degenerate, a boundary vertex at either end, or C and D connected already).
  struct Diamond {
    uint32_t t1, t2, A, B, C, D;
  };
  auto diamond = [&](uint32_t e, Diamond* d) {
    if (ba.is_boundary_edge(e)) return false;
    const uint32_t h = ba.edge_halfedge(e), ht = ba.twin(h);
    *d = {h / 3,
          ht / 3,
          ba.from_vertex(h),
          ba.to_vertex(h),
          ba.to_vertex(HalfedgeConnectivity::next(h)),
          ba.to_vertex(HalfedgeConnectivity::next(ht))};
    return d->t1 != d->t2 && d->C != d->D && !ba.is_boundary_vertex(d->A) &&
           !ba.is_boundary_vertex(d->B) && !base_connected(ba, d->C, d->D);
  };
  // Every diamond's fit with its current and its other diagonal.
  struct Wanted {
    double gain;
    uint32_t e;
  };
  std::vector<Wanted> wanted;
  double misfit = 0;
  size_t fitted = 0;
  fits->state.resize(edges, FlipFits::kUnknown);
  fits->fit.resize(edges);
  // The flippable diamonds; those not fitted yet are fitted each on its own (patches read the
  // cut mesh only).
  struct Candidate {
    uint32_t e;
    Diamond d;
  };
  std::vector<Candidate> candidates;
  std::vector<size_t> unfitted;
  for (uint32_t e = 0; e < edges; ++e) {
    Diamond d{};
    if (!diamond(e, &d)) continue;
    if (fits->state[e] == FlipFits::kUnknown) unfitted.push_back(candidates.size());
    candidates.push_back({e, d});
  }
  SEMIWAVE_RETURN_IF_ERROR(
      parallel::parallel_for(unfitted.size(), b.options.parallel.threads, [&](size_t i) {
        const Candidate& c = candidates[unfitted[i]];
        // The fit needs the diamond's surface points only; its map is solved for the flips
        // alone.
        const std::vector<uint32_t> sites = diamond_sites(b, c.e);
        auto p = diamond_patch(b, c.e, c.d.t1, c.d.t2);
        fits->state[c.e] = FlipFits::kUnfittable;
        if (p.is_ok() && !base_domain::corner_positions(p.value(), sites).empty()) {
          const std::array<Vec3, 4> corners = {
              b.mesh.positions[sites[0]], b.mesh.positions[sites[1]], b.mesh.positions[sites[2]],
              b.mesh.positions[sites[3]]};
          fits->fit[c.e] = base_domain::diamond_fit(p.value().positions, corners);
          fits->state[c.e] = FlipFits::kFitted;
        }
        return Status::ok();
      }));
  for (const Candidate& c : candidates) {
    if (fits->state[c.e] != FlipFits::kFitted) continue;
    const base_domain::DiamondFit fit = fits->fit[c.e];
    misfit += fit.current;
    ++fitted;
    if (fit.flipped < b.options.fidelity.flip_ratio * fit.current) {
      wanted.push_back({fit.current - fit.flipped, c.e});
    }
  }
  // The largest gains first, each diamond sharing no face with one flipped before it.
  std::sort(wanted.begin(), wanted.end(), [](const Wanted& x, const Wanted& y) {
    return x.gain > y.gain || (x.gain == y.gain && x.e < y.e);
  });
  const double least_gain = b.options.fidelity.flip_least_gain * misfit /
                            static_cast<double>(std::max<size_t>(1, fitted));
  std::set<std::pair<uint32_t, uint32_t>> created;
  size_t count = 0;
  for (const Wanted& w : wanted) {
    if (w.gain < least_gain) break;
    const uint32_t e = w.e;
    Diamond d{};
    diamond(e, &d);
    if ((*flipped)[d.t1] || (*flipped)[d.t2] || valence[d.A] < 4 || valence[d.B] < 4 ||
        created.count(edge_key(d.C, d.D))) {
      continue;
    }
    const std::vector<uint32_t> sites = diamond_sites(b, e);
    Patch p;
    std::vector<Vec2> uv;
    if (!map_diamond(b, e, d.t1, d.t2, sites, &p, &uv)) continue;
    // (A, D, C) lies left of D -> C.
    if (!redraw_diagonal(b, e, d.t1, d.t2, p, uv, sites[1], sites[3])) {
      ++b.stats.flips_skipped;  // as a straightening that fails: the edge stays
      continue;
    }
    b.base_triangles[d.t1] = {d.A, d.D, d.C};
    b.base_triangles[d.t2] = {d.D, d.B, d.C};
    (*flipped)[d.t1] = (*flipped)[d.t2] = 1;
    --valence[d.A], --valence[d.B], ++valence[d.C], ++valence[d.D];
    created.insert(edge_key(d.C, d.D));
    ends[e] = edge_key(d.C, d.D);
    ++count;
  }
  b.stats.flipped_edges += count;
  if (count == 0) return Status::ok();
  auto rebuilt = HalfedgeConnectivity::build(b.sites.size(), b.base_triangles);
  if (!rebuilt.is_ok()) {
    return internal("base domain: flipped base triangles are not a manifold: " +
                    rebuilt.status().message());
  }
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> id;
  for (uint32_t e = 0; e < rebuilt.value().edge_count(); ++e) {
    const uint32_t h = rebuilt.value().edge_halfedge(e);
    id[edge_key(rebuilt.value().from_vertex(h), rebuilt.value().to_vertex(h))] = e;
  }
  std::vector<uint32_t> renumbered(edges, kNone);
  for (uint32_t e = 0; e < edges; ++e) {
    const auto it = id.find(ends[e]);
    if (it == id.end()) return internal("base domain: a base edge lost by the flips");
    renumbered[e] = it->second;
  }
  for (uint32_t& c : b.mesh.curve) {
    if (c != kNone) c = renumbered[c];
  }
  b.base_adjacency = std::move(rebuilt).value();
  // The straightening after the flips redraws every edge of a flipped face, which changes the
  // faces on both sides: their diamonds are fitted again in the next pass.
  const HalfedgeConnectivity& nb = b.base_adjacency;
  std::vector<uint8_t> changed(*flipped);
  for (uint32_t f = 0; f < nb.face_count(); ++f) {
    if (!(*flipped)[f]) continue;
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t t = nb.twin(3 * f + k);
      if (t != HalfedgeConnectivity::kInvalid) changed[t / 3] = 1;
    }
  }
  FlipFits next;
  next.state.assign(edges, FlipFits::kUnknown);
  next.fit.resize(edges);
  for (uint32_t e = 0; e < edges; ++e) {
    const uint32_t r = renumbered[e];
    const uint32_t h = nb.edge_halfedge(r), t = nb.twin(h);
    if (changed[h / 3] || (t != HalfedgeConnectivity::kInvalid && changed[t / 3])) continue;
    next.state[r] = fits->state[e];
    next.fit[r] = fits->fit[e];
  }
  *fits = std::move(next);
  return Status::ok();
}

// Maps each base face's region onto its canonical triangle.
Status parameterize_regions(Builder& b, BaseDomain& domain) {
  const size_t faces = b.base_triangles.size();
  domain.charts.assign(faces, {});
  const std::vector<Vec2> canonical = {{0, 0}, {1, 0}, {0, 1}};
  base_domain::PatchMapOptions map_options{b.options.weights};
  std::vector<std::pair<uint32_t, uint32_t>> vertex_chart;  // cut vertex -> (face, chart vertex)
  // The regions' patches in face order (splitting a region's dividing edges changes the cut
  // mesh), then their maps on the builder's threads, then the charts in face order.
  std::vector<Patch> patches(faces);
  std::vector<std::vector<uint32_t>> corners_of(faces);
  for (uint32_t t = 0; t < faces; ++t) {
    const Triangle& bt = b.base_triangles[t];
    const std::vector<uint32_t> corners = {b.sites[bt[0]], b.sites[bt[1]], b.sites[bt[2]]};
    FaceSet set{&CutMesh::region, t, kNone};
    Patch p;
    for (int attempt = 0;; ++attempt) {
      auto patch = base_domain::make_patch(
          b.mesh, base_domain::collect_faces(b.mesh, set, {b.region_seed[t]}),
          "a base face region");
      if (!patch.is_ok()) {
        return internal("base face " + std::to_string(t) + ": " + patch.status().message());
      }
      p = std::move(patch.value());
      if (base_domain::corner_positions(p, corners).empty()) {
        return internal("base face " + std::to_string(t) +
                        ": region boundary does not pass through its three sites in ccw order");
      }
      if (base_domain::split_dividing_edges(b.mesh, p, corners) == 0) break;
      if (attempt == 2)
        return internal("base face " + std::to_string(t) + ": dividing edges remain");
    }
    patches[t] = std::move(p);
    corners_of[t] = corners;
  }
  std::vector<size_t> fallbacks(faces, 0);
  SEMIWAVE_RETURN_IF_ERROR(parallel::parallel_for(
      faces, b.options.parallel.threads,
      [&](size_t t) -> Status {
        const Patch& p = patches[t];
        auto uv = base_domain::map_patch(p, corners_of[t], canonical, map_options, &fallbacks[t]);
        if (!uv.is_ok())
          return internal("base face " + std::to_string(t) + ": " + uv.status().message());
        Chart& chart = domain.charts[t];
        chart.uv = std::move(uv.value());
        chart.xyz = p.positions;
        chart.triangles = p.triangles;
        return Status::ok();
      },
      b.options.parallel.progress_for("charts")));
  vertex_chart.resize(b.mesh.vertex_count(), {kNone, kNone});
  for (uint32_t t = 0; t < faces; ++t) {
    b.stats.param_fallbacks += fallbacks[t];
    const Patch& p = patches[t];
    for (uint32_t i = 0; i < p.vertices.size(); ++i) {
      auto& vc = vertex_chart[p.vertices[i]];
      if (vc.first == kNone) vc = {t, i};
    }
  }
  domain.vertex_map.assign(b.input.vertex_count(), DomainPoint{0, 0.0, 0.0});
  for (uint32_t v = 0; v < b.input.vertex_count() && v < vertex_chart.size(); ++v) {
    const auto [t, i] = vertex_chart[v];
    if (t == kNone) continue;
    const Vec2 q = domain.charts[t].uv[i];
    domain.vertex_map[v] = DomainPoint{t, q.x, q.y};
  }
  return Status::ok();
}

}  // namespace

Result<HalfedgeConnectivity> validate_base_domain_input(const TriMesh& input) {
  if (input.triangles.empty()) {
    return Status(StatusCode::kInvalidMesh, "base domain: the input mesh has no triangles");
  }
  for (size_t i = 0; i < input.positions.size(); ++i) {
    if (!is_finite(input.positions[i])) {
      return Status(StatusCode::kInvalidMesh,
                    "base domain: vertex " + std::to_string(i) + " has a non-finite position");
    }
  }
  auto adjacency = HalfedgeConnectivity::build(input.vertex_count(), input.triangles);
  if (!adjacency.is_ok()) {
    return Status(StatusCode::kInvalidMesh, "base domain: " + adjacency.status().message());
  }
  return adjacency;
}

namespace {

// Curves, straightening and patch maps over a finished tiling.
Result<BaseDomain> domain_from_tiling(const TriMesh& input, const HalfedgeConnectivity& adjacency,
                                      const Tiling& tl, const BaseDomainOptions& options) {
  BaseDomain domain;
  domain.base.triangles = tl.base_triangles;
  auto base_adjacency = HalfedgeConnectivity::build(tl.sites.size(), tl.base_triangles);
  if (!base_adjacency.is_ok()) {
    return internal("base domain: the tiling's base triangles are not a manifold: " +
                    base_adjacency.status().message());
  }
  if (tl.corner_vertex.size() != tl.base_triangles.size() ||
      tl.face_tile.size() != input.face_count()) {
    return internal("base domain: tiling arrays have inconsistent sizes");
  }
  domain.vertex_tile = vertex_tiles(input, adjacency, tl);

  auto start = std::chrono::steady_clock::now();
  Builder b{input,
            options,
            tl,
            tl.base_triangles,
            std::move(base_adjacency).value(),
            base_domain::make_cut_mesh(input, adjacency),
            {},
            {},
            {},
            {},
            {}};
  b.mesh.tile = tl.face_tile;
  b.sites = tl.sites;
  SEMIWAVE_RETURN_IF_ERROR(move_boundary_sites(b));
  SEMIWAVE_RETURN_IF_ERROR(find_chain_points(b));
  SEMIWAVE_RETURN_IF_ERROR(cut_initial_curves(b));
  domain.seconds.curves = seconds_since(start);
  domain.site_vertex = b.sites;  // input vertices: moved sites are interior input vertices
  for (uint32_t s : b.sites) domain.base.positions.push_back(input.positions[s]);

  start = std::chrono::steady_clock::now();
  SEMIWAVE_RETURN_IF_ERROR(straighten(b));
  if (options.fidelity.flip_ratio > 0) {
    // The flipped diamonds' neighbours straightened again in their new diamonds.
    FlipFits fits;
    for (int pass = 0; pass < options.fidelity.flip_passes; ++pass) {
      std::vector<uint8_t> flipped;
      SEMIWAVE_RETURN_IF_ERROR(flip_edges(b, &flipped, &fits));
      if (std::find(flipped.begin(), flipped.end(), 1) == flipped.end()) break;
      SEMIWAVE_RETURN_IF_ERROR(straighten(b, &flipped));
    }
    domain.base.triangles = b.base_triangles;
  }
  domain.seconds.straightening = seconds_since(start);

  start = std::chrono::steady_clock::now();
  SEMIWAVE_RETURN_IF_ERROR(parameterize_regions(b, domain));
  domain.seconds.parameterization = seconds_since(start);
  b.stats.cut_vertices = b.mesh.vertex_count();
  domain.stats = b.stats;
  return domain;
}

// Per base face whose chart misses the fidelity limits, the input vertices that map into it,
// worst first (by how far past its limit the chart is); at most `limit` faces.
std::vector<std::vector<uint32_t>> unfaithful_charts(const BaseDomain& domain, double input_area,
                                                     const FidelityOptions& fidelity,
                                                     size_t limit) {
  const size_t faces = domain.charts.size();
  std::vector<std::pair<double, uint32_t>> bad;
  for (uint32_t f = 0; f < faces; ++f) {
    const ChartStretch s = chart_stretch(domain.charts[f]);
    const double area_share = s.surface_area * static_cast<double>(faces) / input_area;
    const double excess =
        std::max(s.l2 / fidelity.max_stretch, area_share / fidelity.max_area_share);
    if (excess > 1) bad.emplace_back(excess, f);
  }
  std::sort(bad.begin(), bad.end(), std::greater<>());
  if (bad.size() > limit) bad.resize(limit);
  constexpr uint32_t kNoSlot = 0xffffffffu;
  std::vector<uint32_t> slot(faces, kNoSlot);
  std::vector<std::vector<uint32_t>> regions(bad.size());
  for (uint32_t i = 0; i < bad.size(); ++i) slot[bad[i].second] = i;
  for (uint32_t v = 0; v < domain.vertex_map.size(); ++v) {
    const uint32_t f = domain.vertex_map[v].face;
    if (f < faces && slot[f] != kNoSlot) regions[slot[f]].push_back(v);
  }
  return regions;
}

}  // namespace

Result<BaseDomain> build_base_domain(const TriMesh& input, const BaseDomainOptions& options) {
  if (options.target_base_faces < 0 || options.straightening_passes < 0 ||
      options.fidelity.rounds < 0 || !(options.fidelity.max_stretch > 0) ||
      !(options.fidelity.max_area_share > 0) || !(options.fidelity.max_added_sites >= 0) ||
      !(options.fidelity.decimation_spacing >= 0) || options.fidelity.flip_passes < 0 ||
      !(options.fidelity.flip_ratio >= 0 && options.fidelity.flip_ratio <= 1) ||
      !(options.fidelity.flip_least_gain >= 0)) {
    return Status(StatusCode::kInvalidArgument,
                  "base domain: target_base_faces, straightening_passes, fidelity rounds, "
                  "decimation_spacing, flip_passes and flip_least_gain must be >= 0, fidelity "
                  "limits > 0, flip_ratio in [0, 1]");
  }
  auto adjacency = validate_base_domain_input(input);
  if (!adjacency.is_ok()) return adjacency.status();
  auto start = std::chrono::steady_clock::now();
  TilingOptions tiling_options = options.tiling;
  if (options.target_base_faces > 0) tiling_options.target_base_faces = options.target_base_faces;
  if (options.fidelity.decimation_spacing > 0)
    tiling_options.decimation_spacing = options.fidelity.decimation_spacing;
  auto tiling = build_voronoi_tiling(input, adjacency.value(), tiling_options);
  if (!tiling.is_ok()) return tiling.status();
  double tiling_seconds = seconds_since(start);
  auto domain = domain_from_tiling(input, adjacency.value(), tiling.value(), options);
  if (!domain.is_ok()) return domain;

  // Fidelity rounds: a site in each chart that stretches the surface too much or holds too much
  // of it, then the domain again (Eck et al. add sites until their conditions hold; these make
  // fidelity one of them). A round whose tiling or domain fails (whatever the error) keeps the
  // previous domain: the rounds only ever improve on a valid one.
  double input_area = 0;
  for (const Triangle& t : input.triangles) {
    input_area += 0.5 * norm(cross(input.positions[t[1]] - input.positions[t[0]],
                                   input.positions[t[2]] - input.positions[t[0]]));
  }
  const size_t first_sites = tiling.value().sites.size();
  const auto budget = static_cast<size_t>(options.fidelity.max_added_sites * first_sites);
  size_t added = 0;
  // seconds.tiling sums every round's tiling; the other stage times are the last build's.
  for (int round = 0; round < options.fidelity.rounds && added < budget && input_area > 0;
       ++round) {
    const auto regions =
        unfaithful_charts(domain.value(), input_area, options.fidelity, budget - added);
    if (regions.empty()) break;
    start = std::chrono::steady_clock::now();
    auto refined =
        refine_voronoi_tiling(input, adjacency.value(), tiling.value(), regions, tiling_options);
    tiling_seconds += seconds_since(start);
    if (!refined.is_ok()) break;
    BaseDomainOptions round_options = options;
    if (options.parallel.progress) {
      round_options.parallel.progress = [&options, round](const std::string& step, size_t done,
                                                          size_t total) {
        options.parallel.progress("fidelity round " + std::to_string(round + 1) + ": " + step, done,
                                  total);
      };
    }
    auto next = domain_from_tiling(input, adjacency.value(), refined.value(), round_options);
    if (!next.is_ok()) break;  // the previous domain is valid: keep it
    const size_t sites = refined.value().sites.size();
    if (sites <= tiling.value().sites.size()) break;  // the repair pruned what was added
    added = sites - first_sites;
    const size_t rounds = domain.value().stats.fidelity_rounds + 1;
    tiling = std::move(refined);
    domain = std::move(next);
    domain.value().stats.fidelity_rounds = rounds;
    domain.value().stats.fidelity_sites = added;
  }
  domain.value().seconds.tiling = tiling_seconds;
  return domain;
}

}  // namespace semiwave
