// Which coefficients a region of format 2.0 owns (spec/FORMAT-2.md section 3.2): region
// [f0, f1) of base faces owns, at every level, the new vertices on the base edges first met
// in its faces and the new vertices inside its faces. In the semi-regular numbering these are
// two contiguous ranges per level, so a unit's scan needs no per-vertex table.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "codec/common/semi_regular_layout.h"
#include "format/bitplane_coding.h"

namespace semiwave::decoder {

// edge_starts[f] = number of base edges first met in faces 0..f-1 (F0 + 1 entries; the last
// is E0). Linear in F0.
std::vector<uint32_t> first_edge_of_faces(const SemiRegularLayout& layout);

// The two ranges (edge vertices, then interior vertices; either may be empty) of faces
// [f0, f1) at `level` among the level's new vertices; at level 0 (units refining the base
// vertices, which cover every face) all base vertices, then nothing. Preconditions: 0 <=
// level <= layout.levels(), f0 <= f1 <= F0 (f0 = 0, f1 = F0 at level 0), edge_starts from
// first_edge_of_faces(layout).
std::array<format::VertexRange, 2> region_vertex_ranges(const SemiRegularLayout& layout,
                                                        const std::vector<uint32_t>& edge_starts,
                                                        int level, uint32_t f0, uint32_t f1);

// The coefficients per component a unit of `level` scans among: the level's new vertices,
// or at level 0 the base vertices.
uint32_t unit_vertex_count(const SemiRegularLayout& layout, int level);

}  // namespace semiwave::decoder
