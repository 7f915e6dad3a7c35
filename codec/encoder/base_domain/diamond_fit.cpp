#include "codec/encoder/base_domain/diamond_fit.h"

#include <algorithm>

#include "codec/common/triangle_closest_point.h"

namespace semiwave::base_domain {

DiamondFit diamond_fit(const std::vector<Vec3>& xyz, const std::array<Vec3, 4>& corners) {
  const Vec3 &a = corners[0], &d = corners[1], &b = corners[2], &c = corners[3];
  DiamondFit fit;
  for (const Vec3& p : xyz) {
    fit.current += std::min(triangle_distance2(p, a, b, c), triangle_distance2(p, b, a, d));
    fit.flipped += std::min(triangle_distance2(p, a, d, c), triangle_distance2(p, d, b, c));
  }
  return fit;
}

}  // namespace semiwave::base_domain
