// Runs CGAL's polygon-soup readers (OFF, OBJ, PLY, STL) into a PolygonSoup (internal to
// semiwave_mesh; the only place CGAL's I/O is used, and it stays out of every header).
#pragma once

#include <string>
#include <string_view>

#include "codec/common/status.h"
#include "codec/encoder/mesh/polygon_soup.h"

namespace semiwave::mesh_internal {

// Parses `bytes` (the whole file) as `format` ("off", "obj", "ply" or "stl") with
// CGAL::IO::read_OFF / read_OBJ / read_PLY / read_STL. Coordinates are parsed as double;
// every polygon is kept verbatim (non-manifold, duplicate and degenerate ones included).
// OBJ: only the v and f lines reach CGAL (its reader refuses "l" and other keywords, and
// splits corners at spaces only). STL's facets come out indexed: CGAL merges corners with exactly
// the same position. kMalformedInput (naming `path`) when CGAL refuses the file.
Result<PolygonSoup> read_soup_with_cgal(std::string_view bytes, const std::string& format,
                                        const std::string& path);

}  // namespace semiwave::mesh_internal
