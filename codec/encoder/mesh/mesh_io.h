// Reading and writing triangle meshes: OBJ, OFF, PLY (ASCII and binary) and STL.
//
// Reading goes through OpenMesh's readers into a raw polygon soup (non-manifold faces are
// kept, not dropped, so that the mesh report can see them), then polygons are triangulated,
// bit-identical vertices welded and unreferenced vertices dropped. OpenMesh 9's readers parse
// coordinates as float; a cheap pre-scan of our own checks the file's structure (declared
// counts, truncation, non-finite coordinates) and, for ASCII OBJ/OFF/PLY and binary PLY with
// double properties, supplies the coordinates at full double precision.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"

namespace semiwave {

// What read_mesh() did to the file's contents on the way to a TriMesh.
struct MeshReadReport {
  std::string format;                    // "obj", "off", "ply", "stl"
  size_t file_vertices = 0;              // vertices as the reader delivered them
  size_t file_faces = 0;                 // polygons as the reader delivered them
  size_t polygons_triangulated = 0;      // faces with more than 3 corners
  size_t nonconvex_polygons = 0;         // of those, the ones ear-clipped instead of fanned
  size_t duplicate_vertices_welded = 0;  // vertices merged into an identical earlier one
  size_t duplicate_vertices_kept = 0;    // duplicates left apart: merging would pinch fans
  size_t unreferenced_vertices_dropped = 0;
  size_t degenerate_facets_dropped = 0;  // STL only: OpenMesh skips facets with equal corners
  bool double_precision = false;         // positions parsed as double (else OpenMesh's float)
};

// Reads a mesh, choosing the reader by extension (case-insensitive .obj .off .ply .stl).
// Errors, each naming the file and the problem:
//   kIoError           missing, unreadable, or a directory;
//   kUnsupportedFormat unknown extension;
//   kMalformedInput    truncated or corrupt data, non-finite coordinates (naming the vertex),
//                      face indices out of range, faces with fewer than 3 corners;
//   kInvalidMesh       no faces left (an empty mesh).
// Exact duplicates (same x, y, z) are welded unless that would join separate fans of
// triangles into one non-manifold vertex (then that group stays apart: welding repairs split
// seams and STL's repeated corners, it must not create defects).
// Polygons are triangulated: a fan when convex, ear clipping in the polygon's best-fit plane
// otherwise (falling back to a fan if clipping finds no ear, e.g. a self-intersecting polygon).
// The result keeps the file's face order (triangles of one polygon consecutive) and the
// first-occurrence order of the vertices that survive welding and dropping.
Result<TriMesh> read_mesh(const std::string& path, MeshReadReport* report = nullptr);

// Writes by extension: .obj and .off as ASCII with %.17g (exact double round trip), .ply as
// binary little-endian with double x, y, z (exact) and uchar red, green, blue when
// `vertex_colors` is given (one per vertex), .stl as binary STL (float32: the format's limit).
// Colours are only stored in PLY; asking for them with another extension is kInvalidArgument.
Status write_mesh(const std::string& path, const TriMesh& mesh,
                  const std::vector<std::array<uint8_t, 3>>* vertex_colors = nullptr);

}  // namespace semiwave
