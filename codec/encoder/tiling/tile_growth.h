// Internal to the tiling module: the mesh as graphs (vertices by edges, faces by shared edges),
// geodesic distances to a set of sites, and the growth of face tiles from sites.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "codec/common/halfedge.h"
#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"

namespace semiwave::tiling_internal {

constexpr uint32_t kNone = HalfedgeConnectivity::kInvalid;

// Everything about the input the tiling stages look up repeatedly, computed once.
struct MeshGraph {
  const TriMesh* mesh = nullptr;
  const HalfedgeConnectivity* adjacency = nullptr;

  // Vertex graph (CSR): neighbours of v are vertex_neighbors[vertex_start[v] .. vertex_start[v+1]).
  std::vector<uint32_t> vertex_start, vertex_neighbors;
  std::vector<double> vertex_edge_length;
  // Fans: outgoing halfedges of v in ccw order, fan_halfedges[fan_start[v] .. fan_start[v+1]);
  // for a boundary vertex the first one lies on the boundary.
  std::vector<uint32_t> fan_start, fan_halfedges;
  // Face graph: face_neighbor[f][k] across halfedge 3f+k (kNone on the boundary), with the
  // distance between the two centroids.
  std::vector<Vec3> centroid;
  std::vector<double> face_area;
  std::vector<std::array<uint32_t, 3>> face_neighbor;
  std::vector<std::array<double, 3>> face_neighbor_distance;

  std::vector<uint8_t> vertex_used;      // in at least one face
  std::vector<uint8_t> boundary_vertex;  // on an input boundary
  std::vector<uint8_t> near_boundary;    // on or next to an input boundary
  std::vector<uint8_t> feature_corner;   // interior vertex where 3+ sharp creases meet (CAD)
  std::vector<uint8_t> strip_face;       // has a boundary vertex
  std::vector<uint32_t> vertex_loop;     // boundary loop of a boundary vertex, else kNone
  std::vector<std::vector<uint32_t>> loops;

  uint32_t component_count = 0;
  std::vector<uint32_t> face_component, vertex_component;
  std::vector<uint32_t> component_faces, component_loops;
  std::vector<double> component_area;
  std::vector<int64_t> component_euler;

  size_t vertex_count() const { return vertex_used.size(); }
  size_t face_count() const { return centroid.size(); }
  uint32_t fan_size(uint32_t v) const { return fan_start[v + 1] - fan_start[v]; }
  uint32_t fan_face(uint32_t v, uint32_t i) const {
    return HalfedgeConnectivity::face(fan_halfedges[fan_start[v] + i]);
  }
};

MeshGraph build_mesh_graph(const TriMesh& mesh, const HalfedgeConnectivity& adjacency);

// Geodesic (edge-path) distance of every vertex to its nearest source; sources can be added
// one at a time, each addition only visiting the vertices it brings closer.
class VertexDistances {
 public:
  explicit VertexDistances(const MeshGraph& graph);
  void add_source(uint32_t v) { add_sources({v}); }
  void add_sources(const std::vector<uint32_t>& sources);  // one multi-source pass
  double operator[](uint32_t v) const { return distance_[v]; }

 private:
  const MeshGraph* graph_;
  std::vector<double> distance_;
};

// Face tiles grown from sites (tile t grows from sites[t]).
struct FaceTiles {
  std::vector<uint32_t> tile;    // per face
  std::vector<double> distance;  // per face: Dijkstra distance to its site's seed faces
  std::vector<uint8_t> seed;     // per face: a seed face (locked to its site's tile)
};

// Seeds: the faces around each site that no other site claims (a boundary site always claims
// the face of its outgoing boundary edge), taken as one fan interval so tiles stay connected.
// Growth: first over the faces touching an input boundary from the boundary sites only (so
// tiles of interior sites do not reach a boundary), then over everything from every site.
// Fails (kInvalidArgument) when a site gets no seed face or some face stays unreached; the
// message names the site.
Status grow_tiles(const MeshGraph& graph, const std::vector<uint32_t>& sites, FaceTiles* tiles);

// True when v can become a site given `site_of` (per vertex: its tile or kNone): v and every
// site next to it must keep a seed face. `site_of` is changed during the call and restored.
bool can_add_site(const MeshGraph& graph, std::vector<uint32_t>& site_of, uint32_t v);

}  // namespace semiwave::tiling_internal
