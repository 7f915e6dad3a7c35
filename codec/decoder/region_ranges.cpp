#include "codec/decoder/region_ranges.h"

namespace semiwave::decoder {

std::vector<uint32_t> first_edge_of_faces(const SemiRegularLayout& layout) {
  const uint32_t faces = layout.base_face_count();
  std::vector<uint32_t> starts(faces + 1, 0);
  for (uint32_t f = 0; f < faces; ++f) {
    uint32_t met = 0;
    for (uint32_t s = 0; s < 3; ++s) met += layout.is_canonical(3 * f + s) ? 1 : 0;
    starts[f + 1] = starts[f] + met;
  }
  return starts;
}

std::array<format::VertexRange, 2> region_vertex_ranges(const SemiRegularLayout& layout,
                                                        const std::vector<uint32_t>& edge_starts,
                                                        int level, uint32_t f0, uint32_t f1) {
  if (level == 0) return {{{0, layout.vertex_count(0)}, {0, 0}}};  // the base's coordinates
  const uint32_t per_edge = 1u << (level - 1);
  const uint32_t coarse = layout.vertex_count(level - 1);
  std::array<format::VertexRange, 2> r;
  r[0] = {edge_starts[f0] * per_edge, edge_starts[f1] * per_edge};
  if (f0 < f1) {
    const uint32_t end = f1 < layout.base_face_count() ? layout.first_interior_vertex(level, f1)
                                                       : layout.vertex_count(level);
    r[1] = {layout.first_interior_vertex(level, f0) - coarse, end - coarse};
  }
  return r;
}

uint32_t unit_vertex_count(const SemiRegularLayout& layout, int level) {
  return level == 0 ? layout.vertex_count(0)
                    : layout.vertex_count(level) - layout.vertex_count(level - 1);
}

}  // namespace semiwave::decoder
