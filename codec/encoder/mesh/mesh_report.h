// Validation report of a triangle mesh, computed on the raw triangle list WITHOUT assuming it
// is manifold (HalfedgeConnectivity refuses non-manifold input; this says what is wrong).
#pragma once

#include <cstdint>
#include <vector>

#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"

namespace semiwave {

// A triangle is degenerate when it repeats a vertex or its area is at most this fraction of
// the squared bounding-box diagonal (rounding noise of an exactly collinear triangle is
// ~1e-16; real scans' smallest triangles are many orders above 1e-14).
constexpr double kDegenerateRelativeArea = 1e-14;

struct MeshReport {
  static constexpr uint32_t kNone = 0xffffffffu;

  struct Component {
    size_t vertices = 0, edges = 0, faces = 0, boundary_loops = 0;
    int64_t euler_characteristic = 0;  // V - E + F
    int64_t genus = 0;                 // (2 - boundary_loops - euler_characteristic) / 2
  };

  size_t vertices = 0;  // all positions, isolated ones included
  size_t faces = 0;
  size_t edges = 0;  // undirected edges of the non-degenerate triangles
  size_t boundary_edges = 0;
  size_t boundary_loops = 0;
  size_t isolated_vertices = 0;  // used by no triangle; not part of any component
  uint32_t first_isolated_vertex = kNone;
  size_t invalid_indices = 0;  // triangle corners >= vertices (such triangles are ignored)
  uint32_t first_invalid_face = kNone;

  std::vector<Component> components;  // ordered by their first face
  int64_t euler_characteristic = 0;   // sum over components
  int64_t genus = 0;                  // sum over components

  // Edges with more than two triangles, or two whose orientations disagree.
  size_t non_manifold_edges = 0;
  struct {
    uint32_t a = kNone, b = kNone;  // a < b
    size_t faces = 0;
    bool inconsistent_orientation = false;
  } first_non_manifold_edge;

  // Vertices whose triangles form more than one fan (a bow tie, or on a non-manifold edge).
  size_t non_manifold_vertices = 0;
  uint32_t first_non_manifold_vertex = kNone;
  size_t fans_at_first_non_manifold_vertex = 0;

  size_t degenerate_faces = 0;
  uint32_t first_degenerate_face = kNone;
  double min_face_area = 0.0;

  BoundingBox bbox;
  double bbox_diagonal = 0.0;

  bool is_manifold() const { return non_manifold_edges == 0 && non_manifold_vertices == 0; }
};

// Counts everything in one pass over edges (sorted) and corners (union-find), O(F log F).
// Genus is only meaningful for manifold, orientable components. Triangles repeating a vertex
// count as faces and as degenerate but contribute no edges. "First" elements are the lowest
// face / vertex index, or for edges the one whose first triangle comes first.
MeshReport compute_mesh_report(const TriMesh& mesh);

// Number of separate fans of triangles around every vertex (0 for an unused vertex, 1 for a
// manifold one): corners are linked across edges shared by exactly two triangles.
// Triangles repeating a vertex or with indices >= vertex_count are ignored.
std::vector<uint32_t> count_vertex_fans(size_t vertex_count,
                                        const std::vector<Triangle>& triangles);

// What the encoder accepts: at least one face, every index valid, no non-manifold edge or
// vertex, consistent orientation, no isolated vertex, and NO degenerate triangle at all (the
// parameterization's weights and the remesher divide by triangle areas and angles).
// Boundaries and several components are allowed. kInvalidMesh naming the first problem, e.g.
// "the codec needs 2-manifolds: edge (12, 40) has 3 faces".
Status validate_for_codec(const MeshReport& report);

}  // namespace semiwave
