// Reading and writing triangle meshes: OFF, OBJ, PLY, STL, glTF 2.0 (.gltf) and GLB.
//
// OFF, OBJ, PLY and STL are read by CGAL's polygon-soup readers (CGAL::IO::read_OFF, ...:
// double precision, the ASCII OFF variants Geomview defines, non-manifold and duplicate faces kept
// verbatim so that the mesh report and the repair stage see them), after a cheap structure
// scan of our own (format_scan.h) that names what is wrong in a bad file (truncation,
// non-finite coordinates by vertex, out-of-range indices by face and line) and supplies PLY
// triangle strips, which CGAL's PLY reader skips. glTF / GLB are read by tinygltf. Then
// polygons are triangulated, bit-identical vertices welded and unreferenced vertices dropped.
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
  std::string format;  // "obj", "off", "ply", "stl", "gltf", "glb"
  // "CGAL", "tinygltf", "semiwave OFF scan" (OFF except 4OFF) or "semiwave PLY scan" (binary
  // PLY, 8/16-bit face lists)
  std::string reader;
  size_t file_vertices = 0;              // vertices as the reader delivered them
  size_t file_faces = 0;                 // polygons as the reader delivered them
  size_t polygons_triangulated = 0;      // faces with more than 3 corners
  size_t nonconvex_polygons = 0;         // of those, the ones ear-clipped instead of fanned
  size_t duplicate_vertices_welded = 0;  // vertices merged into an identical earlier one
  size_t duplicate_vertices_kept = 0;    // duplicates left apart: merging would pinch fans
  size_t unreferenced_vertices_dropped = 0;
  size_t degenerate_facets_dropped = 0;  // STL only: facets with two corners at one position
  size_t strip_triangles = 0;            // PLY only: triangles from "tristrips" (in file_faces)
  size_t gltf_nodes = 0;                 // glTF only: mesh-carrying node instances read
  size_t gltf_primitives = 0;            // glTF only: triangle primitives read
  size_t gltf_primitives_skipped = 0;    // glTF only: points / lines primitives (no faces)
  bool double_precision = false;         // positions parsed as double (glTF: float32 by spec)
};

// Reads a mesh, choosing the reader by extension (case-insensitive .obj .off .ply .stl .gltf
// .glb). What each format may hold:
//   OFF  [ST][C][N][4]OFF headers (texture coordinates, colours, normals, homogeneous w),
//        counts on the header line or the next, '#' comments and blank lines anywhere,
//        per-face colours after the indices (not "OFF BINARY": CGAL's soup reader misreads
//        Geomview's per-face colour counts);
//   OBJ  v (extra w ignored), f with v, v/vt, v//vn, v/vt/vn corners, negative (relative)
//        indices, polygons; vt, vn, groups, materials ignored;
//   PLY  ASCII and binary (either endianness), any scalar types, extra properties and
//        elements ignored, face lists "vertex_indices" / "vertex_index" (8- and 16-bit ones,
//        which CGAL refuses, are taken from our scan), "tristrips";
//   STL  ASCII and binary; corners welded by exact position (CGAL does it, even where that
//        joins two fans at a point), facets with two coinciding corners dropped and counted;
//   glTF every TRIANGLES / TRIANGLE_STRIP / TRIANGLE_FAN primitive of the default scene
//        (else scene 0, else every root node), node transforms applied, indexed or not, any
//        index component type; a .gltf's external buffers are read beside it.
// Errors, each naming the file and the problem:
//   kIoError           missing, unreadable, or a directory;
//   kUnsupportedFormat unknown extension, nOFF, binary OFF;
//   kMalformedInput    truncated or corrupt data, non-finite coordinates (naming the vertex),
//                      face indices out of range, faces with fewer than 3 corners, and files
//                      the library (CGAL, tinygltf) refuses;
//   kInvalidMesh       no faces in the file, or none left (a point set, an empty mesh):
//                      "holds no faces".
// Exact duplicates (same x, y, z) are welded unless that would join separate fans of
// triangles into one non-manifold vertex (then that group stays apart: welding repairs split
// seams, glTF's per-primitive vertices and STL's repeated corners, it must not create defects).
// Non-manifold and duplicate faces are kept as they are (mesh_repair.h deals with them).
// Polygons are triangulated: a fan when convex, ear clipping in the polygon's best-fit plane
// otherwise (falling back to a fan if clipping finds no ear, e.g. a self-intersecting polygon).
// The result keeps the file's face order (triangles of one polygon consecutive; PLY strips
// after the faces; glTF primitives in scene traversal order) and the first-occurrence order
// of the vertices that survive welding and dropping.
Result<TriMesh> read_mesh(const std::string& path, MeshReadReport* report = nullptr);

// Writes by extension: .obj and .off as ASCII with %.17g (exact double round trip), .ply as
// binary little-endian with double x, y, z (exact) and uchar red, green, blue when
// `vertex_colors` is given (one per vertex), .stl as binary STL (float32: the format's limit),
// .glb and .gltf with tinygltf as one indexed primitive (float32 VEC3 positions with min/max,
// uint32 indices, asset.generator "semiwave"); a .gltf is one self-contained JSON file with
// its buffer embedded as a base64 data: URI (no side .bin to lose).
// Colours are only stored in PLY; asking for them with another extension is kInvalidArgument.
Status write_mesh(const std::string& path, const TriMesh& mesh,
                  const std::vector<std::array<uint8_t, 3>>* vertex_colors = nullptr);

}  // namespace semiwave
