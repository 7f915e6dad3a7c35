#include "codec/encoder/mesh/mesh_report.h"

#include <algorithm>
#include <limits>
#include <string>

#include "codec/common/union_find.h"
#include "codec/encoder/mesh/edge_key_sort.h"

namespace semiwave {
namespace {

// One corner's view of an edge: the triangle and whether it runs from the lower vertex.
struct EdgeUse {
  uint64_t key;  // lower vertex << 32 | higher vertex
  uint32_t face;
  bool forward;  // the triangle's halfedge goes lower -> higher
};

uint32_t corner_of(const Triangle& t, uint32_t face, uint32_t v) {
  return 3 * face + (t[0] == v ? 0u : (t[1] == v ? 1u : 2u));
}

}  // namespace

MeshReport compute_mesh_report(const TriMesh& mesh) {
  MeshReport r;
  r.vertices = mesh.vertex_count();
  r.faces = mesh.face_count();
  r.bbox = bounding_box(mesh.positions);
  r.bbox_diagonal = r.bbox.diagonal();
  const auto& tris = mesh.triangles;

  // Usable triangles: valid indices, three distinct vertices.
  std::vector<char> usable(tris.size(), 0);
  const double area_floor = kDegenerateRelativeArea * r.bbox_diagonal * r.bbox_diagonal;
  r.min_face_area = std::numeric_limits<double>::infinity();
  for (uint32_t f = 0; f < tris.size(); ++f) {
    const Triangle& t = tris[f];
    if (t[0] >= r.vertices || t[1] >= r.vertices || t[2] >= r.vertices) {
      if (r.invalid_indices++ == 0) r.first_invalid_face = f;
      continue;
    }
    const bool repeats = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    const double area = triangle_area(mesh, t);
    r.min_face_area = std::min(r.min_face_area, area);
    if (repeats || 2.0 * area <= area_floor) {
      if (r.degenerate_faces++ == 0) r.first_degenerate_face = f;
    }
    usable[f] = !repeats;
  }
  if (r.faces == 0 || r.invalid_indices == r.faces) r.min_face_area = 0.0;

  // Edges: sort every triangle side by its vertex pair; a run of equal keys is one edge.
  std::vector<EdgeUse> uses;
  uses.reserve(3 * tris.size());
  for (uint32_t f = 0; f < tris.size(); ++f) {
    if (!usable[f]) continue;
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = tris[f][k], b = tris[f][(k + 1) % 3];
      const uint32_t lo = std::min(a, b), hi = std::max(a, b);
      uses.push_back({(static_cast<uint64_t>(lo) << 32) | hi, f, a == lo});
    }
  }
  // Corners around a vertex are one fan when linked across two-triangle edges. (Made before
  // the sort: after it, GCC 12 warns of a memset out of bounds in the constructor, falsely.)
  UnionFind fans(3 * tris.size());
  UnionFind vertex_sets(r.vertices);
  mesh_internal::stable_sort_by_edge_key(&uses, r.vertices);

  for (uint32_t f = 0; f < tris.size(); ++f) {
    if (tris[f][0] < r.vertices && tris[f][1] < r.vertices && tris[f][2] < r.vertices) {
      vertex_sets.unite(tris[f][0], tris[f][1]);
      vertex_sets.unite(tris[f][0], tris[f][2]);
    }
  }
  struct BoundaryEdge {
    uint32_t a, b, face;
  };
  std::vector<BoundaryEdge> boundary;
  std::vector<uint64_t> edge_keys;  // for the per-component edge counts
  uint32_t first_bad_edge_face = MeshReport::kNone;
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    const size_t n = j - i;
    const auto a = static_cast<uint32_t>(uses[i].key >> 32);
    const auto b = static_cast<uint32_t>(uses[i].key & 0xffffffffu);
    edge_keys.push_back(uses[i].key);
    bool bad = n > 2;
    const bool inconsistent = n == 2 && uses[i].forward == uses[i + 1].forward;
    bad = bad || inconsistent;
    if (n == 1) boundary.push_back({a, b, uses[i].face});
    if (n == 2) {
      const uint32_t f = uses[i].face, g = uses[i + 1].face;
      fans.unite(corner_of(tris[f], f, a), corner_of(tris[g], g, a));
      fans.unite(corner_of(tris[f], f, b), corner_of(tris[g], g, b));
    }
    if (bad) {
      ++r.non_manifold_edges;
      const uint32_t first_face = uses[i].face;  // stable sort: lowest face of this edge
      if (first_face < first_bad_edge_face) {
        first_bad_edge_face = first_face;
        r.first_non_manifold_edge.a = a;
        r.first_non_manifold_edge.b = b;
        r.first_non_manifold_edge.faces = n;
        r.first_non_manifold_edge.inconsistent_orientation = inconsistent;
      }
    }
    i = j;
  }
  r.edges = edge_keys.size();
  r.boundary_edges = boundary.size();

  // Fans per vertex: corners that are their own set's root.
  std::vector<uint32_t> fan_count(r.vertices, 0);
  std::vector<char> referenced(r.vertices, 0);
  for (uint32_t f = 0; f < tris.size(); ++f) {
    for (uint32_t k = 0; k < 3; ++k) {
      const uint32_t v = tris[f][k];
      if (v >= r.vertices) continue;
      referenced[v] = 1;
      if (usable[f] && fans.find(3 * f + k) == 3 * f + k) ++fan_count[v];
    }
  }
  for (uint32_t v = 0; v < r.vertices; ++v) {
    if (!referenced[v]) {
      if (r.isolated_vertices++ == 0) r.first_isolated_vertex = v;
    } else if (fan_count[v] > 1) {
      if (r.non_manifold_vertices++ == 0) {
        r.first_non_manifold_vertex = v;
        r.fans_at_first_non_manifold_vertex = fan_count[v];
      }
    }
  }

  // Boundary loops: boundary edges linked where they meet in the same fan.
  UnionFind loops(boundary.size());
  std::vector<uint32_t> fan_boundary_edge(3 * tris.size(), MeshReport::kNone);
  for (uint32_t e = 0; e < boundary.size(); ++e) {
    const Triangle& t = tris[boundary[e].face];
    for (uint32_t v : {boundary[e].a, boundary[e].b}) {
      const uint32_t fan = fans.find(corner_of(t, boundary[e].face, v));
      if (fan_boundary_edge[fan] == MeshReport::kNone) {
        fan_boundary_edge[fan] = e;
      } else {
        loops.unite(fan_boundary_edge[fan], e);
      }
    }
  }

  // Components, numbered by first face.
  std::vector<uint32_t> component_of_root(r.vertices, MeshReport::kNone);
  for (uint32_t f = 0; f < tris.size(); ++f) {
    if (tris[f][0] >= r.vertices || tris[f][1] >= r.vertices || tris[f][2] >= r.vertices) continue;
    const uint32_t root = vertex_sets.find(tris[f][0]);
    if (component_of_root[root] == MeshReport::kNone) {
      component_of_root[root] = static_cast<uint32_t>(r.components.size());
      r.components.emplace_back();
    }
    ++r.components[component_of_root[root]].faces;
  }
  auto component = [&](uint32_t v) { return component_of_root[vertex_sets.find(v)]; };
  for (uint32_t v = 0; v < r.vertices; ++v) {
    if (referenced[v]) ++r.components[component(v)].vertices;
  }
  for (uint64_t key : edge_keys) ++r.components[component(static_cast<uint32_t>(key >> 32))].edges;
  for (uint32_t e = 0; e < boundary.size(); ++e) {
    if (loops.find(e) == e) {
      ++r.boundary_loops;
      ++r.components[component(boundary[e].a)].boundary_loops;
    }
  }
  for (MeshReport::Component& c : r.components) {
    c.euler_characteristic = static_cast<int64_t>(c.vertices) - static_cast<int64_t>(c.edges) +
                             static_cast<int64_t>(c.faces);
    c.genus = (2 - static_cast<int64_t>(c.boundary_loops) - c.euler_characteristic) / 2;
    r.euler_characteristic += c.euler_characteristic;
    r.genus += c.genus;
  }
  return r;
}

std::vector<uint32_t> count_vertex_fans(size_t vertex_count, const std::vector<Triangle>& tris) {
  const auto usable = [&](const Triangle& t) {
    return t[0] < vertex_count && t[1] < vertex_count && t[2] < vertex_count && t[0] != t[1] &&
           t[1] != t[2] && t[0] != t[2];
  };
  std::vector<EdgeUse> uses;
  uses.reserve(3 * tris.size());
  for (uint32_t f = 0; f < tris.size(); ++f) {
    if (!usable(tris[f])) continue;
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = tris[f][k], b = tris[f][(k + 1) % 3];
      const uint32_t lo = std::min(a, b), hi = std::max(a, b);
      uses.push_back({(static_cast<uint64_t>(lo) << 32) | hi, f, a == lo});
    }
  }
  mesh_internal::stable_sort_by_edge_key(&uses, vertex_count);
  UnionFind fans(3 * tris.size());
  for (size_t i = 0; i < uses.size();) {
    size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    if (j - i == 2) {
      const auto a = static_cast<uint32_t>(uses[i].key >> 32);
      const auto b = static_cast<uint32_t>(uses[i].key & 0xffffffffu);
      const uint32_t f = uses[i].face, g = uses[i + 1].face;
      fans.unite(corner_of(tris[f], f, a), corner_of(tris[g], g, a));
      fans.unite(corner_of(tris[f], f, b), corner_of(tris[g], g, b));
    }
    i = j;
  }
  std::vector<uint32_t> count(vertex_count, 0);
  for (uint32_t f = 0; f < tris.size(); ++f) {
    if (!usable(tris[f])) continue;
    for (uint32_t k = 0; k < 3; ++k) count[tris[f][k]] += fans.find(3 * f + k) == 3 * f + k;
  }
  return count;
}

Status validate_for_codec(const MeshReport& r) {
  const auto refuse = [](const std::string& why) { return Status(StatusCode::kInvalidMesh, why); };
  const auto more = [](size_t count) {
    return count > 1 ? " (and " + std::to_string(count - 1) + " more)" : std::string();
  };
  if (r.faces == 0) return refuse("the codec needs a non-empty mesh: it has no faces");
  if (r.invalid_indices > 0) {
    return refuse("triangle " + std::to_string(r.first_invalid_face) +
                  " refers to a vertex beyond the " + std::to_string(r.vertices) + " vertices" +
                  more(r.invalid_indices));
  }
  if (r.non_manifold_edges > 0) {
    const auto& e = r.first_non_manifold_edge;
    const std::string edge = "edge (" + std::to_string(e.a) + ", " + std::to_string(e.b) + ")";
    if (e.inconsistent_orientation) {
      return refuse("the codec needs consistently oriented 2-manifolds: the two faces of " + edge +
                    " disagree in orientation" + more(r.non_manifold_edges));
    }
    return refuse("the codec needs 2-manifolds: " + edge + " has " + std::to_string(e.faces) +
                  " faces" + more(r.non_manifold_edges));
  }
  if (r.non_manifold_vertices > 0) {
    return refuse("the codec needs 2-manifolds: the faces around vertex " +
                  std::to_string(r.first_non_manifold_vertex) + " form " +
                  std::to_string(r.fans_at_first_non_manifold_vertex) + " separate fans" +
                  more(r.non_manifold_vertices));
  }
  if (r.degenerate_faces > 0) {
    return refuse("the codec needs non-degenerate triangles (later stages divide by areas): face " +
                  std::to_string(r.first_degenerate_face) + " has zero area" +
                  more(r.degenerate_faces));
  }
  if (r.isolated_vertices > 0) {
    return refuse("the codec needs every vertex in a face: vertex " +
                  std::to_string(r.first_isolated_vertex) + " belongs to none" +
                  more(r.isolated_vertices));
  }
  return Status::ok();
}

}  // namespace semiwave
