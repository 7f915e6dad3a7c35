// Cutting the cut mesh along a straight segment drawn in a planar parameterization of a
// sub-mesh (a disc). Serves the initial base-edge curves, edge straightening and anything
// that later needs to cut along a parameter-space line.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/common/status.h"
#include "codec/common/vec3.h"
#include "codec/encoder/base_domain/cut_mesh.h"

namespace semiwave::base_domain {

// The faces a walk may enter: those whose label (mesh.*labels) is `first` or `second`.
struct FaceSet {
  std::vector<uint32_t> CutMesh::*labels = &CutMesh::tile;
  uint32_t first = kNone, second = kNone;
  bool contains(const CutMesh& mesh, uint32_t f) const {
    const uint32_t l = (mesh.*labels)[f];
    return l == first || l == second;
  }
};

struct SegmentOptions {
  // A crossing closer than this fraction of the crossed edge's length to one of its ends moves
  // to that end instead of splitting (no slivers), unless that end is locked (or outside the
  // segment's cone of `fan`).
  double snap = 0.02;
  uint32_t crossable_curve = kNone;  // a curve the segment may cross (the one it replaces)
  // Directions (in the parameter domain) of the other segments from the same start vertex, drawn
  // before or after this one (a fan, as the curves from a site). The walk then snaps only to
  // vertices strictly closer in angle to this segment than to each of them: every path of the
  // fan stays in its own convex cone, so no path's snapping can put it across another segment.
  std::vector<Vec2> fan;
};

// Walks the straight segment uv[from] -> uv[to] through the faces of `faces` (their uv must be a
// valid planar embedding, e.g. a Tutte map of the disc they form) and splits every edge it
// crosses, so that the segment becomes a chain of cut-mesh edges. Preconditions: `from` and `to`
// are vertices of faces in `faces`; the segment lies inside the union of those faces (true for a
// convex parameter domain). uv grows with every new vertex. `locked` (per vertex, grown as
// needed) marks vertices the walk may not snap to (sub-mesh boundary, earlier curves); the
// path's vertices are locked on return. The path's edges are NOT marked as a curve: the caller
// does that (mark_path). Errors (kInternal, naming the vertices) when the walk leaves the face
// set, would cross a curve or boundary, or does not arrive within a bounded number of steps;
// the mesh is then still valid (only refined), with no curve changed.
Status insert_segment(CutMesh& mesh, std::vector<Vec2>& uv, uint32_t from, uint32_t to,
                      const FaceSet& faces, const SegmentOptions& options,
                      std::vector<uint8_t>& locked, std::vector<uint32_t>* path);

// The halfedge from -> to, or kNone.
uint32_t find_halfedge(const CutMesh& mesh, uint32_t from, uint32_t to);

// Marks both halfedges of every edge of the vertex chain `path` with `curve`.
Status mark_path(CutMesh& mesh, const std::vector<uint32_t>& path, uint32_t curve);

}  // namespace semiwave::base_domain
