// Structure checks of mesh files, run before OpenMesh's readers (internal to semiwave_mesh).
//
// OpenMesh 9's readers accept truncated files (an OFF declaring more vertices than it holds
// yields uninitialised indices), silently drop OBJ vertices with "nan" coordinates, return an
// empty mesh for a truncated binary STL, and parse coordinates as float. These scans walk the
// file once, cheaply, and report such problems by name and place; for formats whose
// coordinates they parse they also return them at full double precision.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "codec/common/status.h"
#include "codec/common/vec3.h"

namespace semiwave::mesh_internal {

struct FileScan {
  // When known, the counts OpenMesh's reader must deliver too (a cross-check of both parsers).
  bool vertex_count_known = false;
  size_t vertex_count = 0;
  bool polygon_count_known = false;
  size_t polygon_count = 0;
  bool exact_positions = false;  // `positions` holds every vertex at the file's full precision
  std::vector<Vec3> positions;
};

// Each takes the whole file's bytes; `path` only names the file in messages. Errors are
// kMalformedInput (kUnsupportedFormat for variants OpenMesh cannot read either).
Result<FileScan> scan_off(std::string_view bytes, const std::string& path);
Result<FileScan> scan_obj(std::string_view bytes, const std::string& path);
Result<FileScan> scan_ply(std::string_view bytes, const std::string& path);
Result<FileScan> scan_stl(std::string_view bytes, const std::string& path);

}  // namespace semiwave::mesh_internal
