// The raw contents of a mesh file before any clean-up: positions and polygons exactly as a
// reader delivered them (internal to semiwave_mesh).
#pragma once

#include <cstdint>
#include <vector>

#include "codec/common/vec3.h"

namespace semiwave::mesh_internal {

struct PolygonSoup {
  std::vector<Vec3> positions;
  // Polygon p has corners indices[offsets[p] .. offsets[p + 1]); indices as read, unchecked.
  std::vector<int64_t> indices;
  std::vector<size_t> offsets{0};

  size_t polygon_count() const { return offsets.size() - 1; }
  size_t corner_count(size_t p) const { return offsets[p + 1] - offsets[p]; }
};

}  // namespace semiwave::mesh_internal
