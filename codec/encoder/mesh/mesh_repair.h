// Repair before the codec: turns a triangle soup into a mesh validate_for_codec accepts (an
// oriented 2-manifold, possibly with boundary and several components, without degenerate
// triangles or isolated vertices), moving no geometry and counting every change.
//
// read_mesh keeps what the file holds (non-manifold elements included, so the report can show
// them); the encoder's callers read through read_mesh_for_codec, which repairs, so every mesh
// the corpus's readers accept can be encoded (as Draco and OpenMesh's importer take them).
#pragma once

#include <cstddef>
#include <string>

#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"
#include "codec/encoder/mesh/mesh_io.h"

namespace semiwave {

// What repair_mesh changed. Every input vertex is kept, welded, or dropped as unreferenced;
// every input face is kept (possibly flipped, possibly split in two) or dropped for one reason:
//   output_vertices = input_vertices - duplicate_vertices_welded - unreferenced_vertices_dropped
//                     + vertices_added_by_splitting + boundary_joining_edges_split
//   output_faces    = input_faces - invalid_faces_dropped - degenerate_faces_dropped
//                     - duplicate_faces_dropped + 2 * boundary_joining_edges_split
// (each boundary-joining edge split adds a midpoint vertex and turns its 2 faces into 4).
struct RepairReport {
  size_t input_vertices = 0, input_faces = 0;
  size_t output_vertices = 0, output_faces = 0;

  size_t invalid_faces_dropped = 0;      // a corner index >= the vertex count
  size_t degenerate_faces_dropped = 0;   // a repeated vertex, or area by kDegenerateRelativeArea
  size_t duplicate_vertices_welded = 0;  // merged into an earlier vertex at the same position
  size_t duplicate_vertices_kept = 0;    // left apart: welding would pinch separate fans
  size_t duplicate_faces_dropped = 0;    // same three vertices as an earlier face, either winding
  size_t unreferenced_vertices_dropped = 0;

  // Splitting into manifold sheets. An edge with more than two faces keeps pairs of faces that
  // run it in opposite directions (in face order) glued, the other faces become separate
  // sheets; a vertex whose faces then form k > 1 fans gets k - 1 copies at the same position.
  size_t non_manifold_edges_split = 0;     // edges that had more than two faces
  size_t non_manifold_vertices_split = 0;  // vertices that got at least one copy
  size_t vertices_added_by_splitting = 0;  // copies made (for any of the reasons here)
  size_t non_orientable_edges_cut = 0;     // glued edges cut so a component becomes orientable

  size_t components_reoriented = 0;  // components with at least one face flipped
  size_t faces_flipped = 0;

  size_t boundary_joining_edges_split = 0;  // separate_boundary_loops' midpoint splits

  // True when the output differs from the input in any way (duplicate_vertices_kept is not a
  // change).
  bool changed() const;
};

// One line naming each non-zero count ("nothing to repair" when unchanged), e.g.
// "2 non-manifold vertices split (+2 vertices), 14 faces flipped in 1 component".
std::string repair_summary(const RepairReport& report);

// Repairs `in` (any triangle list over positions that are all finite) into a mesh that
// validate_for_codec(compute_mesh_report(out)) accepts. In order:
//  1. faces with an index out of range are dropped, then degenerate faces (a repeated vertex,
//     or twice the area <= kDegenerateRelativeArea * diagonal^2, the diagonal of the vertices
//     the remaining faces use, as compute_mesh_report judges the output);
//  2. exactly coinciding positions are welded into the first of them, as read_mesh does:
//     unless the welded vertex would have more than one fan (then that group stays apart);
//  3. duplicate faces (same vertex set, either orientation) are dropped, the first one kept;
//  4. faces are glued across edges (two faces, or opposite-running pairs on an edge with more),
//     each glued component is oriented by breadth-first flipping from its first face: a closed
//     component to positive signed volume (normals out), an open one to the winding most of
//     its faces already have (ties: its first face's); a glued edge whose faces still disagree
//     (a Moebius band, a Klein bottle) is cut; then every vertex gets one copy per fan;
//  5. unreferenced vertices are dropped;
//  6. separate_boundary_loops splits interior edges joining two boundary loops at midpoints.
// No position moves: every output vertex is an input position or (6.) an edge midpoint, and the
// surface (the set of non-degenerate triangles, duplicates counted once) is the same.
// Order: surviving input vertices keep their relative order and come first, then the copies
// (by original vertex, then fan), then midpoints; faces keep their order, the first halves of
// split faces in place, the second halves appended. A mesh validate_for_codec accepts comes
// back identical (all counts 0) unless a closed component has negative volume (flipped) or an
// interior edge joins two boundary loops (split). O(F log F) in time.
// Only exact duplicates are welded: no mesh of the corpus (libcgal-demo's 143) has distinct
// positions within 1e-6 of the bounding-box diagonal of each other, so no tolerance is used.
// A Moebius cut falls where the breadth-first fronts meet (one edge for a band), not where the
// input's winding flips, so up to half of such a component's faces may be flipped.
// Errors: kInvalidArgument for a non-finite position; kInvalidMesh when no face is left
// (naming why: empty, or every face degenerate or out of range); kInternal if the result still
// fails validate_for_codec (a bug; e.g. a midpoint split (6.) halving a face to below the
// degenerate area, which needs a face within a factor 2 of kDegenerateRelativeArea).
Result<TriMesh> repair_mesh(const TriMesh& in, RepairReport* report = nullptr);

// read_mesh, then repair_mesh: what every caller that feeds the codec uses. Reports optional.
Result<TriMesh> read_mesh_for_codec(const std::string& path, MeshReadReport* read_report = nullptr,
                                    RepairReport* repair_report = nullptr);

}  // namespace semiwave
