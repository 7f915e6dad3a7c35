// The cut mesh (overlay): the input triangles refined by splitting edges where curves cross
// them. Every vertex lies exactly on the input surface (an input vertex, or a point interpolated
// on an edge of a face that itself lies in one input face), and every face remembers the input
// face it lies in. Curves are chains of cut-mesh edges, marked per halfedge (both sides).
//
// Halfedge h = 3 * f + k runs from triangles[f][k] to triangles[f][(k + 1) % 3], as in
// HalfedgeConnectivity; the twins are maintained here as edges are split.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/common/halfedge.h"
#include "codec/common/tri_mesh.h"
#include "codec/common/vec3.h"

namespace semiwave::base_domain {

inline constexpr uint32_t kNone = 0xffffffffu;

struct CutMesh {
  std::vector<Vec3> positions;
  std::vector<Triangle> triangles;
  std::vector<uint32_t> twin;        // per halfedge; kNone on the input boundary
  std::vector<uint32_t> curve;       // per halfedge: id of the curve it belongs to, or kNone
  std::vector<uint32_t> input_face;  // per face
  std::vector<uint32_t> tile;        // per face: Voronoi tile
  std::vector<uint32_t> region;      // per face: base face whose region holds it (kNone before)
  std::vector<uint32_t> vertex_halfedge;  // per vertex: one outgoing halfedge (kNone if isolated)

  size_t vertex_count() const { return positions.size(); }
  size_t face_count() const { return triangles.size(); }
  static uint32_t next(uint32_t h) { return h - h % 3 + (h % 3 + 1) % 3; }
  static uint32_t prev(uint32_t h) { return h - h % 3 + (h % 3 + 2) % 3; }
  uint32_t from(uint32_t h) const { return triangles[h / 3][h % 3]; }
  uint32_t to(uint32_t h) const { return triangles[h / 3][(h % 3 + 1) % 3]; }
};

// The input itself, unrefined. `adjacency` must have been built from mesh.triangles.
CutMesh make_cut_mesh(const TriMesh& mesh, const HalfedgeConnectivity& adjacency);

// Splits the edge of halfedge h at parameter t in (0, 1) from from(h) to to(h), splitting the
// one or two faces on it. Returns the new vertex. Face h/3 keeps the part at from(h) and the new
// faces copy the labels of the face they came from; curve marks follow the halves. When `uv` is
// given (indexed by vertex), the new vertex gets the interpolated uv appended.
uint32_t split_edge(CutMesh& mesh, uint32_t h, double t, std::vector<Vec2>* uv = nullptr);

// Outgoing halfedges of v, one per incident face, in counter-clockwise order (for a boundary
// vertex, starting at the face after the boundary).
std::vector<uint32_t> outgoing_halfedges(const CutMesh& mesh, uint32_t v);

}  // namespace semiwave::base_domain
