// Structure checks of mesh files, run before CGAL's readers (internal to semiwave_mesh).
//
// CGAL's readers answer a bad file with a bare `false` (and OBJ's accepts an index one past
// the last vertex, PLY's has no triangle strips). These scans walk the file once, cheaply,
// and report truncation, non-finite coordinates, out-of-range indices and short faces by
// name and place (vertex, face, line or byte), so that the user learns what is wrong; they
// also give the declared counts, cross-checked against what CGAL delivers.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "codec/common/status.h"
#include "codec/common/vec3.h"
#include "codec/encoder/mesh/polygon_soup.h"

namespace semiwave::mesh_internal {

struct FileScan {
  // When known, the counts CGAL's reader must deliver too (a cross-check of both parsers).
  bool vertex_count_known = false;
  size_t vertex_count = 0;
  bool polygon_count_known = false;
  size_t polygon_count = 0;
  bool exact_positions = false;  // `positions` holds every vertex at the file's full precision
  std::vector<Vec3> positions;
  // PLY only: the triangles of a "tristrips" element (its vertex_indices lists, strips
  // separated by -1, every other triangle flipped to keep the orientation), corners in
  // triples. CGAL's PLY reader ignores that element; read_mesh appends these to its faces.
  std::vector<int64_t> strip_triangles;
  // PLY only: the face lists hold 8- or 16-bit indices, which CGAL's PLY reader refuses;
  // then `faces` holds them (indices and offsets), read_mesh uses them with `positions`.
  bool narrow_face_indices = false;
  // OFF with x y z positions (not 4OFF), binary PLY with at most one face index list:
  // `positions` and `faces` hold the whole file, parsed as CGAL's reader parses it (every
  // number correctly rounded, or binary values widened; tests compare the two on the dev
  // meshes), so read_mesh needs no second parse.
  bool complete_soup = false;
  PolygonSoup faces;  // with narrow_face_indices or complete_soup
};

// Each takes the whole file's bytes; `path` only names the file in messages. Errors are
// kMalformedInput (kUnsupportedFormat for nOFF and binary OFF, which CGAL misreads).
Result<FileScan> scan_off(std::string_view bytes, const std::string& path);
Result<FileScan> scan_obj(std::string_view bytes, const std::string& path);
Result<FileScan> scan_ply(std::string_view bytes, const std::string& path);
Result<FileScan> scan_stl(std::string_view bytes, const std::string& path);

}  // namespace semiwave::mesh_internal
