#include "codec/encoder/stream/region_boxes.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace semiwave::stream {
namespace {

// The nearest binary32 at or below (at or above) v, so that the stored box contains v.
float floor_f32(double v) {
  float f = static_cast<float>(v);
  if (static_cast<double>(f) > v) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}

float ceil_f32(double v) {
  float f = static_cast<float>(v);
  if (static_cast<double>(f) < v) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

}  // namespace

uint32_t group_first_face(uint32_t faces, uint32_t groups, uint32_t g) {
  return static_cast<uint32_t>(uint64_t{faces} * g / groups);
}

std::vector<format::RegionGroup> region_groups(const SemiRegularLayout& layout, uint32_t groups,
                                               const std::vector<Vec3>& finest) {
  const uint32_t faces = layout.base_face_count();
  const int J = layout.levels();
  std::vector<format::RegionGroup> out(groups);
  std::vector<uint32_t> triangles;
  for (uint32_t g = 0; g < groups; ++g) {
    const uint32_t f0 = group_first_face(faces, groups, g);
    const uint32_t f1 = group_first_face(faces, groups, g + 1);
    triangles.resize(3 * (size_t{f1 - f0} << (2 * J)));
    layout.write_triangles(J, f0, f1, triangles.data());
    double lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::numeric_limits<double>::infinity();
      hi[k] = -lo[k];
    }
    for (uint32_t v : triangles) {
      const Vec3& p = finest[v];
      const double c[3] = {p.x, p.y, p.z};
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], c[k]);
        hi[k] = std::max(hi[k], c[k]);
      }
    }
    format::RegionGroup& r = out[g];
    r.first_face = f0;
    r.face_count = f1 - f0;
    for (int k = 0; k < 3; ++k) {
      r.bbox_min[k] = floor_f32(lo[k]);
      r.bbox_max[k] = ceil_f32(hi[k]);
    }
  }
  return out;
}

}  // namespace semiwave::stream
