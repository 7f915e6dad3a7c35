// The groups of base faces of a region stream and their boxes (spec/FORMAT-2.md 4.3): group
// g of G covers faces [F0 g / G, F0 (g + 1) / G), and its box holds every finest-level
// position of its faces, rounded outward to binary32.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/common/semi_regular_layout.h"
#include "codec/common/vec3.h"
#include "format/region_index.h"

namespace semiwave::stream {

// First face of group g of `groups` over `faces` base faces (g = groups: faces).
uint32_t group_first_face(uint32_t faces, uint32_t groups, uint32_t g);

// Preconditions: 1 <= groups <= F0, finest has the layout's finest vertex count.
std::vector<format::RegionGroup> region_groups(const SemiRegularLayout& layout, uint32_t groups,
                                               const std::vector<Vec3>& finest);

}  // namespace semiwave::stream
