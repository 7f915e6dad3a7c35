// Runs OpenMesh's reader for a file into a PolygonSoup (internal to semiwave_mesh; the only
// place OpenMesh is used, and it stays out of every header).
#pragma once

#include <string>

#include "codec/common/status.h"
#include "codec/encoder/mesh/polygon_soup.h"

namespace semiwave::mesh_internal {

// Reads `path` with OpenMesh's IOManager (reader chosen by extension) through an importer
// that records every vertex and face verbatim: OpenMesh's own mesh importer would drop or
// duplicate non-manifold faces. Coordinates come out of OpenMesh 9 as float.
// kMalformedInput when OpenMesh refuses the file.
Result<PolygonSoup> read_soup_with_openmesh(const std::string& path);

}  // namespace semiwave::mesh_internal
