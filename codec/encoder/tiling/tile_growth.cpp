#include "codec/encoder/tiling/tile_growth.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>

namespace semiwave::tiling_internal {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kSharpCosine = 0.5;  // creases: dihedral normals more than 60 degrees apart
using QueueEntry = std::pair<double, uint32_t>;
using MinQueue = std::priority_queue<QueueEntry, std::vector<QueueEntry>, std::greater<QueueEntry>>;

// The site (tile) that claims face f as a seed, or kNone: the site at the start of a boundary
// halfedge of f; otherwise the only site among f's corners.
uint32_t claiming_site(const MeshGraph& graph, const std::vector<uint32_t>& site_of, uint32_t f) {
  const HalfedgeConnectivity& he = *graph.adjacency;
  for (uint32_t k = 0; k < 3; ++k) {
    const uint32_t h = 3 * f + k;
    if (he.is_boundary_halfedge(h) && site_of[he.from_vertex(h)] != kNone) {
      return site_of[he.from_vertex(h)];
    }
  }
  uint32_t found = kNone;
  for (uint32_t v : (*graph.mesh).triangles[f]) {
    if (site_of[v] == kNone) continue;
    if (found != kNone) return kNone;
    found = site_of[v];
  }
  return found;
}

// Seed faces of site s: one maximal interval of its fan claimed by it (for a boundary site the
// one starting at its outgoing boundary edge when that face is its own, else the longest).
std::vector<uint32_t> seed_faces(const MeshGraph& graph, const std::vector<uint32_t>& site_of,
                                 uint32_t s) {
  const uint32_t tile = site_of[s];
  const uint32_t n = graph.fan_size(s);
  std::vector<uint8_t> mine(n);
  for (uint32_t i = 0; i < n; ++i)
    mine[i] = claiming_site(graph, site_of, graph.fan_face(s, i)) == tile;
  const bool closed = !graph.boundary_vertex[s];
  std::vector<uint32_t> best;
  if (!closed && n > 0 && mine[0]) {
    for (uint32_t i = 0; i < n && mine[i]; ++i) best.push_back(graph.fan_face(s, i));
    return best;
  }
  if (closed && std::all_of(mine.begin(), mine.end(), [](uint8_t m) { return m != 0; })) {
    for (uint32_t i = 0; i < n; ++i) best.push_back(graph.fan_face(s, i));
    return best;
  }
  // Longest run; for a closed fan start right after a face that is not ours so runs do not wrap.
  uint32_t start = 0;
  if (closed) {
    while (start < n && mine[start]) ++start;
  }
  uint32_t best_begin = 0, best_length = 0;
  for (uint32_t i = 0; i < n;) {
    const uint32_t idx = (start + i) % n;
    if (!mine[idx]) {
      ++i;
      continue;
    }
    uint32_t length = 0;
    while (i + length < n && mine[(start + i + length) % n]) ++length;
    if (length > best_length) {
      best_length = length;
      best_begin = idx;
    }
    i += length;
  }
  for (uint32_t i = 0; i < best_length; ++i)
    best.push_back(graph.fan_face(s, (best_begin + i) % n));
  return best;
}

}  // namespace

MeshGraph build_mesh_graph(const TriMesh& mesh, const HalfedgeConnectivity& he) {
  MeshGraph g;
  g.mesh = &mesh;
  g.adjacency = &he;
  const size_t nv = mesh.vertex_count();
  const size_t nf = mesh.face_count();

  g.vertex_used.assign(nv, 0);
  g.boundary_vertex.assign(nv, 0);
  g.fan_start.assign(nv + 1, 0);
  g.vertex_start.assign(nv + 1, 0);
  for (uint32_t v = 0; v < nv; ++v) {
    const std::vector<uint32_t> fan = he.outgoing_halfedges(v);
    g.vertex_used[v] = !fan.empty();
    g.boundary_vertex[v] = he.is_boundary_vertex(v);
    g.fan_start[v + 1] = g.fan_start[v] + static_cast<uint32_t>(fan.size());
    g.fan_halfedges.insert(g.fan_halfedges.end(), fan.begin(), fan.end());
    const std::vector<uint32_t> ring = he.one_ring(v);
    g.vertex_start[v + 1] = g.vertex_start[v] + static_cast<uint32_t>(ring.size());
    for (uint32_t w : ring) {
      g.vertex_neighbors.push_back(w);
      g.vertex_edge_length.push_back(distance(mesh.positions[v], mesh.positions[w]));
    }
  }
  g.near_boundary = g.boundary_vertex;
  for (uint32_t v = 0; v < nv; ++v) {
    if (!g.boundary_vertex[v]) continue;
    for (uint32_t i = g.vertex_start[v]; i < g.vertex_start[v + 1]; ++i) {
      g.near_boundary[g.vertex_neighbors[i]] = 1;
    }
  }

  g.centroid.resize(nf);
  g.face_area.resize(nf);
  g.strip_face.assign(nf, 0);
  for (uint32_t f = 0; f < nf; ++f) {
    const Triangle& t = mesh.triangles[f];
    g.centroid[f] =
        (1.0 / 3.0) * (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]);
    g.face_area[f] = triangle_area(mesh, t);
    g.strip_face[f] = g.boundary_vertex[t[0]] || g.boundary_vertex[t[1]] || g.boundary_vertex[t[2]];
  }
  g.face_neighbor.resize(nf);
  g.face_neighbor_distance.resize(nf);
  for (uint32_t f = 0; f < nf; ++f) {
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t twin = he.twin(3 * f + k);
      g.face_neighbor[f][k] = twin == kNone ? kNone : HalfedgeConnectivity::face(twin);
      g.face_neighbor_distance[f][k] =
          twin == kNone ? 0.0
                        : distance(g.centroid[f], g.centroid[HalfedgeConnectivity::face(twin)]);
    }
  }

  // Feature corners: at least three incident edges whose faces' normals differ by > 60 degrees.
  std::vector<Vec3> normal(nf);
  for (uint32_t f = 0; f < nf; ++f)
    normal[f] = normalized(triangle_normal_unnormalized(mesh, mesh.triangles[f]));
  std::vector<uint32_t> sharp(nv, 0);
  for (uint32_t h = 0; h < he.halfedge_count(); ++h) {
    const uint32_t twin = he.twin(h);
    if (twin == kNone || twin < h) continue;
    if (dot(normal[h / 3], normal[twin / 3]) < kSharpCosine) {
      ++sharp[he.from_vertex(h)];
      ++sharp[he.to_vertex(h)];
    }
  }
  g.feature_corner.assign(nv, 0);
  for (uint32_t v = 0; v < nv; ++v) g.feature_corner[v] = sharp[v] >= 3 && !g.boundary_vertex[v];

  g.loops = he.boundary_loops();
  g.vertex_loop.assign(nv, kNone);
  for (uint32_t l = 0; l < g.loops.size(); ++l) {
    for (uint32_t v : g.loops[l]) g.vertex_loop[v] = l;
  }

  g.face_component = he.face_components(&g.component_count);
  g.vertex_component.assign(nv, kNone);
  g.component_faces.assign(g.component_count, 0);
  g.component_loops.assign(g.component_count, 0);
  g.component_area.assign(g.component_count, 0.0);
  g.component_euler.assign(g.component_count, 0);
  for (uint32_t f = 0; f < nf; ++f) {
    const uint32_t c = g.face_component[f];
    g.component_faces[c] += 1;
    g.component_area[c] += g.face_area[f];
    g.component_euler[c] += 1;
    for (uint32_t v : mesh.triangles[f]) {
      if (g.vertex_component[v] == kNone) {
        g.vertex_component[v] = c;
        g.component_euler[c] += 1;
      }
    }
  }
  for (uint32_t e = 0; e < he.edge_count(); ++e) {
    g.component_euler[g.face_component[HalfedgeConnectivity::face(he.edge_halfedge(e))]] -= 1;
  }
  for (const auto& loop : g.loops) g.component_loops[g.vertex_component[loop.front()]] += 1;
  return g;
}

VertexDistances::VertexDistances(const MeshGraph& graph)
    : graph_(&graph), distance_(graph.vertex_count(), kInfinity) {}

void VertexDistances::add_sources(const std::vector<uint32_t>& sources) {
  MinQueue queue;
  for (uint32_t source : sources) {
    distance_[source] = 0.0;
    queue.push({0.0, source});
  }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance_[v]) continue;
    for (uint32_t i = graph_->vertex_start[v]; i < graph_->vertex_start[v + 1]; ++i) {
      const uint32_t w = graph_->vertex_neighbors[i];
      const double dw = d + graph_->vertex_edge_length[i];
      if (dw < distance_[w]) {
        distance_[w] = dw;
        queue.push({dw, w});
      }
    }
  }
}

bool can_add_site(const MeshGraph& graph, std::vector<uint32_t>& site_of, uint32_t v) {
  if (!graph.vertex_used[v] || site_of[v] != kNone) return false;
  site_of[v] = std::numeric_limits<uint32_t>::max() - 1;  // any tile id not in use
  bool ok = !seed_faces(graph, site_of, v).empty();
  for (uint32_t i = graph.vertex_start[v]; ok && i < graph.vertex_start[v + 1]; ++i) {
    const uint32_t w = graph.vertex_neighbors[i];
    if (site_of[w] != kNone && seed_faces(graph, site_of, w).empty()) ok = false;
  }
  site_of[v] = kNone;
  return ok;
}

Status grow_tiles(const MeshGraph& graph, const std::vector<uint32_t>& sites, FaceTiles* tiles) {
  const size_t nf = graph.face_count();
  std::vector<uint32_t> site_of(graph.vertex_count(), kNone);
  for (uint32_t t = 0; t < sites.size(); ++t) site_of[sites[t]] = t;

  tiles->tile.assign(nf, kNone);
  tiles->distance.assign(nf, kInfinity);
  tiles->seed.assign(nf, 0);
  for (uint32_t t = 0; t < sites.size(); ++t) {
    const std::vector<uint32_t> seeds = seed_faces(graph, site_of, sites[t]);
    if (seeds.empty()) {
      return Status(StatusCode::kInvalidArgument, "site " + std::to_string(t) + " (vertex " +
                                                      std::to_string(sites[t]) +
                                                      ") has no face of its own");
    }
    for (uint32_t f : seeds) {
      tiles->tile[f] = t;
      tiles->distance[f] = 0.0;
      tiles->seed[f] = 1;
    }
  }

  // Dijkstra over faces; `allowed` limits the faces that may be (re)labelled.
  std::vector<uint8_t> locked = tiles->seed;
  auto grow = [&](MinQueue& queue, const std::vector<uint8_t>* allowed) {
    while (!queue.empty()) {
      const auto [d, f] = queue.top();
      queue.pop();
      if (d > tiles->distance[f]) continue;
      for (uint32_t k = 0; k < 3; ++k) {
        const uint32_t g = graph.face_neighbor[f][k];
        if (g == kNone || locked[g] || (allowed && !(*allowed)[g])) continue;
        const double dg = d + graph.face_neighbor_distance[f][k];
        if (dg < tiles->distance[g]) {
          tiles->distance[g] = dg;
          tiles->tile[g] = tiles->tile[f];
          queue.push({dg, g});
        }
      }
    }
  };

  if (!graph.loops.empty()) {
    MinQueue queue;
    for (uint32_t f = 0; f < nf; ++f) {
      if (tiles->seed[f] && graph.boundary_vertex[sites[tiles->tile[f]]]) queue.push({0.0, f});
    }
    grow(queue, &graph.strip_face);
    for (uint32_t f = 0; f < nf; ++f) {
      if (graph.strip_face[f] && tiles->tile[f] != kNone) locked[f] = 1;
    }
  }
  MinQueue queue;
  for (uint32_t f = 0; f < nf; ++f) {
    if (tiles->tile[f] != kNone) queue.push({tiles->distance[f], f});
  }
  grow(queue, nullptr);
  for (uint32_t f = 0; f < nf; ++f) {
    if (tiles->tile[f] == kNone) {
      return Status(StatusCode::kInvalidArgument,
                    "face " + std::to_string(f) + " is in component " +
                        std::to_string(graph.face_component[f]) + " which has no site");
    }
  }
  return Status::ok();
}

}  // namespace semiwave::tiling_internal
