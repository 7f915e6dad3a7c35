// The independent checker of voronoi_tiling.h's conditions: it recomputes everything from the
// face labels with its own (simple, set-based) bookkeeping, sharing nothing with the builder.
#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "codec/encoder/tiling/voronoi_tiling.h"

namespace semiwave {
namespace {

constexpr uint32_t kNone = HalfedgeConnectivity::kInvalid;

Status fail(const std::string& message) {
  return Status(StatusCode::kInvalidMesh, "Eck condition violated: " + message);
}
std::string num(uint64_t x) { return std::to_string(x); }

// Tiles of v's faces in ccw order.
std::vector<uint32_t> fan_tiles(const HalfedgeConnectivity& he, const Tiling& tiling, uint32_t v) {
  std::vector<uint32_t> out;
  for (uint32_t h : he.outgoing_halfedges(v))
    out.push_back(tiling.face_tile[HalfedgeConnectivity::face(h)]);
  return out;
}

// Number of maximal intervals of tile t in a fan (cyclic when `closed`).
int intervals(const std::vector<uint32_t>& fan, uint32_t t, bool closed) {
  int starts = 0;
  bool any = false;
  for (size_t i = 0; i < fan.size(); ++i) {
    if (fan[i] != t) continue;
    any = true;
    const bool start = i == 0 ? (!closed || fan.back() != t) : fan[i - 1] != t;
    starts += start;
  }
  return any && starts == 0 ? 1 : starts;  // a closed fan wholly in t
}

// Connected components of a set of edges (given as vertex pairs): per component its vertices
// and the vertices of odd or zero degree.
struct EdgeComponent {
  std::set<uint32_t> vertices;
  std::vector<uint32_t> degree_one;
  bool branched = false;
};
std::vector<EdgeComponent> edge_components(
    const std::vector<std::pair<uint32_t, uint32_t>>& edges) {
  std::map<uint32_t, std::vector<uint32_t>> links;
  for (const auto& [a, b] : edges) {
    links[a].push_back(b);
    links[b].push_back(a);
  }
  std::vector<EdgeComponent> out;
  std::set<uint32_t> done;
  for (const auto& entry : links) {
    if (done.count(entry.first)) continue;
    EdgeComponent c;
    std::vector<uint32_t> stack{entry.first};
    done.insert(entry.first);
    while (!stack.empty()) {
      const uint32_t v = stack.back();
      stack.pop_back();
      c.vertices.insert(v);
      const std::vector<uint32_t>& next = links[v];
      if (next.size() == 1) c.degree_one.push_back(v);
      if (next.size() > 2) c.branched = true;
      for (uint32_t w : next) {
        if (done.insert(w).second) stack.push_back(w);
      }
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

Status check_eck_conditions(const TriMesh& mesh, const HalfedgeConnectivity& he,
                            const Tiling& tiling) {
  const size_t nf = mesh.face_count();
  const size_t nt = tiling.sites.size();
  // (0) labels and sites.
  if (tiling.face_tile.size() != nf)
    return fail("face_tile has " + num(tiling.face_tile.size()) + " entries for " + num(nf) +
                " faces");
  if (nt == 0) return fail("no tiles");
  std::set<uint32_t> distinct_sites(tiling.sites.begin(), tiling.sites.end());
  if (distinct_sites.size() != nt) return fail("two tiles share a site");
  std::vector<std::vector<uint32_t>> tile_faces(nt);
  for (uint32_t f = 0; f < nf; ++f) {
    if (tiling.face_tile[f] >= nt) return fail("face " + num(f) + " has no valid tile");
    tile_faces[tiling.face_tile[f]].push_back(f);
  }
  for (uint32_t t = 0; t < nt; ++t) {
    if (tiling.sites[t] >= mesh.vertex_count())
      return fail("site of tile " + num(t) + " is not a vertex");
    bool touches_site = false;
    for (uint32_t f : tile_faces[t]) {
      const Triangle& tri = mesh.triangles[f];
      touches_site =
          touches_site || std::find(tri.begin(), tri.end(), tiling.sites[t]) != tri.end();
    }
    if (!touches_site)
      return fail("tile " + num(t) + " has no face at its site " + num(tiling.sites[t]));
  }

  // (1) discs: connected, one interval per vertex, Euler characteristic 1.
  for (uint32_t t = 0; t < nt; ++t) {
    std::set<uint32_t> reached{tile_faces[t].front()};
    std::vector<uint32_t> stack{tile_faces[t].front()};
    while (!stack.empty()) {
      const uint32_t f = stack.back();
      stack.pop_back();
      for (uint32_t k = 0; k < 3; ++k) {
        const uint32_t twin = he.twin(3 * f + k);
        if (twin == kNone) continue;
        const uint32_t g = HalfedgeConnectivity::face(twin);
        if (tiling.face_tile[g] == t && reached.insert(g).second) stack.push_back(g);
      }
    }
    if (reached.size() != tile_faces[t].size()) return fail("tile " + num(t) + " is not connected");
    std::set<uint32_t> vertices;
    std::set<std::pair<uint32_t, uint32_t>> edges;
    for (uint32_t f : tile_faces[t]) {
      const Triangle& tri = mesh.triangles[f];
      for (int k = 0; k < 3; ++k) {
        vertices.insert(tri[k]);
        edges.insert({std::min(tri[k], tri[(k + 1) % 3]), std::max(tri[k], tri[(k + 1) % 3])});
      }
    }
    const auto euler = static_cast<int64_t>(vertices.size()) - static_cast<int64_t>(edges.size()) +
                       static_cast<int64_t>(tile_faces[t].size());
    if (euler != 1)
      return fail("tile " + num(t) + " has Euler characteristic " + std::to_string(euler));
  }
  std::vector<uint32_t> corner_tiles_key;  // filled below for (6)
  std::map<uint32_t, std::vector<uint32_t>> three_tile_vertices;
  for (uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    const std::vector<uint32_t> fan = fan_tiles(he, tiling, v);
    if (fan.empty()) continue;
    const bool closed = !he.is_boundary_vertex(v);
    std::vector<uint32_t> order;  // tiles by first appearance, ccw
    for (uint32_t t : fan) {
      if (std::find(order.begin(), order.end(), t) != order.end()) continue;
      if (intervals(fan, t, closed) != 1)
        return fail("tile " + num(t) + " touches itself at vertex " + num(v));
      order.push_back(t);
    }
    // (3) crowding.
    if (closed && order.size() > 3)
      return fail(num(order.size()) + " tiles meet at vertex " + num(v));
    if (!closed && order.size() > 2)
      return fail(num(order.size()) + " tiles meet at boundary vertex " + num(v));
    if (closed && order.size() == 3) {
      // Rotate so the sequence starts at an interval start: first-appearance order is then ccw.
      size_t s = 0;
      while (fan[s] == fan[(s + fan.size() - 1) % fan.size()]) ++s;
      std::vector<uint32_t> ccw;
      for (size_t i = 0; i < fan.size(); ++i) {
        const uint32_t t = fan[(s + i) % fan.size()];
        if (std::find(ccw.begin(), ccw.end(), t) == ccw.end()) ccw.push_back(t);
      }
      three_tile_vertices[v] = ccw;
    }
  }

  // (2) chains between two tiles, (4) boundary chains, (5) neighbours.
  std::map<std::pair<uint32_t, uint32_t>, std::vector<std::pair<uint32_t, uint32_t>>> shared;
  std::vector<std::vector<std::pair<uint32_t, uint32_t>>> on_boundary(nt);
  std::vector<std::set<uint32_t>> neighbours(nt);
  for (uint32_t h = 0; h < he.halfedge_count(); ++h) {
    const uint32_t a = tiling.face_tile[HalfedgeConnectivity::face(h)];
    const uint32_t u = he.from_vertex(h), w = he.to_vertex(h);
    if (he.is_boundary_halfedge(h)) {
      on_boundary[a].push_back({u, w});
      continue;
    }
    const uint32_t b = tiling.face_tile[HalfedgeConnectivity::face(he.twin(h))];
    if (a < b) {
      shared[{a, b}].push_back({u, w});
      neighbours[a].insert(b);
      neighbours[b].insert(a);
    }
  }
  for (const auto& [pair, edges] : shared) {
    const std::string name = "tiles " + num(pair.first) + " and " + num(pair.second);
    const std::vector<EdgeComponent> chains = edge_components(edges);
    if (chains.size() > 1) return fail(name + " share " + num(chains.size()) + " chains");
    const EdgeComponent& c = chains.front();
    if (c.branched || c.degree_one.size() != 2)
      return fail(name + " share a closed or branched chain");
    if (he.is_boundary_vertex(c.degree_one[0]) && he.is_boundary_vertex(c.degree_one[1])) {
      return fail(name + " share a chain with both ends on the input boundary");
    }
  }
  for (uint32_t t = 0; t < nt; ++t) {
    if (on_boundary[t].empty()) {
      if (neighbours[t].size() < 3)
        return fail("tile " + num(t) + " has " + num(neighbours[t].size()) + " neighbouring tiles");
      continue;
    }
    const std::vector<EdgeComponent> chains = edge_components(on_boundary[t]);
    if (chains.size() != 1)
      return fail("tile " + num(t) + " touches the input boundary in " + num(chains.size()) +
                  " chains");
    if (!chains.front().vertices.count(tiling.sites[t])) {
      return fail("tile " + num(t) +
                  " touches the input boundary but its site is not on that chain");
    }
  }
  const std::vector<std::vector<uint32_t>> loops = he.boundary_loops();
  for (size_t l = 0; l < loops.size(); ++l) {
    std::set<uint32_t> tiles;
    for (uint32_t v : loops[l]) {
      for (uint32_t h : he.outgoing_halfedges(v)) {
        if (he.is_boundary_halfedge(h))
          tiles.insert(tiling.face_tile[HalfedgeConnectivity::face(h)]);
      }
    }
    if (tiles.size() < 3)
      return fail("boundary loop " + num(l) + " meets " + num(tiles.size()) + " tiles");
  }

  // (6) the dual.
  if (tiling.base_triangles.size() != tiling.corner_vertex.size()) {
    return fail("base_triangles and corner_vertex differ in size");
  }
  if (tiling.base_triangles.size() != three_tile_vertices.size()) {
    return fail(num(tiling.base_triangles.size()) + " base triangles for " +
                num(three_tile_vertices.size()) + " vertices where three tiles meet");
  }
  for (size_t i = 0; i < tiling.base_triangles.size(); ++i) {
    auto it = three_tile_vertices.find(tiling.corner_vertex[i]);
    if (it == three_tile_vertices.end())
      return fail("base triangle " + num(i) + " has no three-tile corner");
    const Triangle& b = tiling.base_triangles[i];
    const std::vector<uint32_t>& c = it->second;
    bool same = false;
    for (int r = 0; r < 3; ++r)
      same = same || (b[0] == c[r] && b[1] == c[(r + 1) % 3] && b[2] == c[(r + 2) % 3]);
    if (!same)
      return fail("base triangle " + num(i) + " does not list its tiles ccw around vertex " +
                  num(it->first));
  }
  return Status::ok();
}

}  // namespace semiwave
