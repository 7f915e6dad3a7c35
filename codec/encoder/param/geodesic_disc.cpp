#include "codec/encoder/param/geodesic_disc.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>

namespace semiwave::param {
namespace {

constexpr uint32_t kNone = HalfedgeConnectivity::kInvalid;

// Keeps the faces with keep[f] set, renumbering vertices in their previous order.
void keep_faces(const std::vector<char>& keep, GeodesicDisc* disc) {
  std::vector<uint32_t> new_index(disc->patch.vertex_count(), kNone);
  for (size_t f = 0; f < keep.size(); ++f) {
    if (!keep[f]) continue;
    for (uint32_t v : disc->patch.triangles[f]) new_index[v] = 0;
  }
  GeodesicDisc out;
  for (uint32_t v = 0; v < new_index.size(); ++v) {
    if (new_index[v] == kNone) continue;
    new_index[v] = static_cast<uint32_t>(out.source_vertex.size());
    out.source_vertex.push_back(disc->source_vertex[v]);
    out.patch.positions.push_back(disc->patch.positions[v]);
  }
  for (size_t f = 0; f < keep.size(); ++f) {
    if (!keep[f]) continue;
    const Triangle& t = disc->patch.triangles[f];
    out.patch.triangles.push_back({new_index[t[0]], new_index[t[1]], new_index[t[2]]});
    out.source_face.push_back(disc->source_face[f]);
  }
  out.center = new_index[disc->center];  // kNone if the centre was cut away
  *disc = std::move(out);
}

// Removes every interior edge whose two endpoints are both on the boundary ("dividing" edge, e.g.
// the inner edge of an ear triangle), by cutting the disc along it and keeping the larger part.
// Such an edge makes a triangle with three corners on one side of a polygon boundary collinear,
// the one way a convex-combination map onto a (non-strictly) convex polygon can degenerate.
void remove_dividing_edges(GeodesicDisc* disc) {
  for (;;) {
    const TriMesh& patch = disc->patch;
    if (patch.face_count() <= 1) return;
    auto built = HalfedgeConnectivity::build(patch.vertex_count(), patch.triangles);
    if (!built.is_ok()) return;  // cannot happen for a region of a manifold mesh
    const HalfedgeConnectivity& c = built.value();
    std::vector<char> keep(patch.face_count(), 1);
    // Ears first, all at once: a face with two boundary edges hangs on its third edge only.
    bool removed_ear = false;
    for (uint32_t f = 0; f < patch.face_count(); ++f) {
      int boundary_edges = 0;
      for (uint32_t k = 0; k < 3; ++k) boundary_edges += c.is_boundary_halfedge(3 * f + k);
      if (boundary_edges == 2) {
        keep[f] = 0;
        removed_ear = true;
      }
    }
    if (removed_ear) {
      keep_faces(keep, disc);
      continue;
    }
    uint32_t dividing = kNone;
    for (uint32_t h = 0; h < c.halfedge_count() && dividing == kNone; ++h) {
      if (!c.is_boundary_halfedge(h) && c.is_boundary_vertex(c.from_vertex(h)) &&
          c.is_boundary_vertex(c.to_vertex(h))) {
        dividing = h;
      }
    }
    if (dividing == kNone) return;
    // Flood the faces on one side without crossing the dividing edge.
    std::vector<char> side(patch.face_count(), 0);
    std::vector<uint32_t> stack = {HalfedgeConnectivity::face(dividing)};
    side[stack.back()] = 1;
    size_t side_faces = 1;
    while (!stack.empty()) {
      const uint32_t f = stack.back();
      stack.pop_back();
      for (uint32_t k = 0; k < 3; ++k) {
        const uint32_t h = 3 * f + k;
        const uint32_t t = c.twin(h);
        if (t == kNone || h == dividing || t == dividing) continue;
        const uint32_t g = HalfedgeConnectivity::face(t);
        if (!side[g]) {
          side[g] = 1;
          ++side_faces;
          stack.push_back(g);
        }
      }
    }
    const bool keep_side = 2 * side_faces >= patch.face_count();
    for (uint32_t f = 0; f < patch.face_count(); ++f) keep[f] = (side[f] != 0) == keep_side;
    keep_faces(keep, disc);
  }
}

}  // namespace

std::vector<double> edge_geodesic_distance(const TriMesh& mesh,
                                           const HalfedgeConnectivity& adjacency, uint32_t source) {
  std::vector<double> distance_to(mesh.vertex_count(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  distance_to[source] = 0.0;
  queue.push({0.0, source});
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance_to[v]) continue;
    for (uint32_t w : adjacency.one_ring(v)) {
      const double candidate = d + distance(mesh.positions[v], mesh.positions[w]);
      if (candidate < distance_to[w]) {
        distance_to[w] = candidate;
        queue.push({candidate, w});
      }
    }
  }
  return distance_to;
}

Result<GeodesicDisc> cut_geodesic_disc(const TriMesh& mesh, const HalfedgeConnectivity& adjacency,
                                       uint32_t center, size_t target_vertices) {
  if (center >= mesh.vertex_count() || adjacency.outgoing(center) == kNone) {
    return Status(StatusCode::kInvalidArgument,
                  "disc centre " + std::to_string(center) + " is not a vertex of any face");
  }
  if (target_vertices < 3) {
    return Status(StatusCode::kInvalidArgument, "a disc needs at least 3 vertices");
  }
  const std::vector<double> dist = edge_geodesic_distance(mesh, adjacency, center);
  auto key = [&](uint32_t f) {
    const Triangle& t = mesh.triangles[f];
    return std::max({dist[t[0]], dist[t[1]], dist[t[2]]});
  };

  std::vector<char> in_region(mesh.face_count(), 0);
  std::vector<uint32_t> region_faces_at(mesh.vertex_count(), 0);  // region faces per vertex
  std::vector<uint32_t> patch_index(mesh.vertex_count(), kNone);
  GeodesicDisc disc;
  using Entry = std::pair<double, uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> candidates;

  auto add_face = [&](uint32_t f) {
    in_region[f] = 1;
    disc.source_face.push_back(f);
    Triangle local{};
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = mesh.triangles[f][k];
      if (patch_index[v] == kNone) {
        patch_index[v] = static_cast<uint32_t>(disc.source_vertex.size());
        disc.source_vertex.push_back(v);
      }
      ++region_faces_at[v];
      local[k] = patch_index[v];
      const uint32_t twin = adjacency.twin(3 * f + k);
      if (twin != kNone && !in_region[HalfedgeConnectivity::face(twin)]) {
        const uint32_t g = HalfedgeConnectivity::face(twin);
        candidates.push({key(g), g});
      }
    }
    disc.patch.triangles.push_back(local);
  };
  // The disc property is kept iff the face meets the region in one edge plus a new vertex, or in
  // two edges (which then share the face's third corner).
  auto keeps_disc = [&](uint32_t f) {
    int shared_edges = 0, region_vertices = 0;
    for (int k = 0; k < 3; ++k) {
      const uint32_t twin = adjacency.twin(3 * f + k);
      if (twin != kNone && in_region[HalfedgeConnectivity::face(twin)]) ++shared_edges;
      if (region_faces_at[mesh.triangles[f][k]] > 0) ++region_vertices;
    }
    return (shared_edges == 1 && region_vertices == 2) ||
           (shared_edges == 2 && region_vertices == 3);
  };

  // Seed: the centre's nearest face, with the centre as patch vertex 0.
  patch_index[center] = 0;
  disc.source_vertex.push_back(center);
  uint32_t seed = kNone;
  for (uint32_t h : adjacency.outgoing_halfedges(center)) {
    const uint32_t f = HalfedgeConnectivity::face(h);
    if (seed == kNone || key(f) < key(seed)) seed = f;
  }
  add_face(seed);
  while (disc.source_vertex.size() < target_vertices && !candidates.empty()) {
    const uint32_t f = candidates.top().second;
    candidates.pop();
    if (!in_region[f] && keeps_disc(f)) add_face(f);
  }
  disc.center = 0;
  disc.patch.positions.reserve(disc.source_vertex.size());
  for (uint32_t v : disc.source_vertex) disc.patch.positions.push_back(mesh.positions[v]);
  remove_dividing_edges(&disc);
  return disc;
}

}  // namespace semiwave::param
