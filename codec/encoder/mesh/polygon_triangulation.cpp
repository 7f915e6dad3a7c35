#include "codec/encoder/mesh/polygon_triangulation.h"

#include <cmath>

namespace semiwave {
namespace {

void fan(const std::vector<uint32_t>& corners, std::vector<Triangle>* out) {
  for (size_t i = 1; i + 1 < corners.size(); ++i) {
    out->push_back({corners[0], corners[i], corners[i + 1]});
  }
}

// Is q inside or on triangle (a, b, c), whose orientation is `sign`?
bool in_triangle(Vec2 q, Vec2 a, Vec2 b, Vec2 c, double sign) {
  return sign * cross(b - a, q - a) >= 0 && sign * cross(c - b, q - b) >= 0 &&
         sign * cross(a - c, q - c) >= 0;
}

}  // namespace

PolygonSplit triangulate_polygon(const std::vector<Vec3>& positions,
                                 const std::vector<uint32_t>& corners, std::vector<Triangle>* out) {
  const size_t n = corners.size();
  if (n == 3) {
    out->push_back({corners[0], corners[1], corners[2]});
    return PolygonSplit::kTriangle;
  }
  // Newell's normal; project along its dominant axis.
  Vec3 normal;
  for (size_t i = 0; i < n; ++i) {
    const Vec3& p = positions[corners[i]];
    const Vec3& q = positions[corners[(i + 1) % n]];
    normal += Vec3{(p.y - q.y) * (p.z + q.z), (p.z - q.z) * (p.x + q.x), (p.x - q.x) * (p.y + q.y)};
  }
  int axis = 0;
  for (int k = 1; k < 3; ++k) {
    if (std::abs(normal[k]) > std::abs(normal[axis])) axis = k;
  }
  if (normal[axis] == 0.0) {
    fan(corners, out);
    return PolygonSplit::kFanFallback;
  }
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  std::vector<Vec2> p(n);
  for (size_t i = 0; i < n; ++i) p[i] = {positions[corners[i]][u], positions[corners[i]][v]};
  const double sign = normal[axis] > 0 ? 1.0 : -1.0;

  bool convex = true;
  for (size_t i = 0; i < n && convex; ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % n], c = p[(i + 2) % n];
    convex = sign * cross(b - a, c - b) >= 0;
  }
  if (convex) {
    fan(corners, out);
    return PolygonSplit::kFan;
  }

  std::vector<size_t> ring(n);
  for (size_t i = 0; i < n; ++i) ring[i] = i;
  while (ring.size() > 3) {
    bool clipped = false;
    for (size_t i = 0; i < ring.size() && !clipped; ++i) {
      const size_t ia = ring[(i + ring.size() - 1) % ring.size()], ib = ring[i],
                   ic = ring[(i + 1) % ring.size()];
      if (sign * cross(p[ib] - p[ia], p[ic] - p[ib]) <= 0) continue;  // reflex or flat corner
      bool empty = true;
      for (size_t j : ring) {
        if (j != ia && j != ib && j != ic && in_triangle(p[j], p[ia], p[ib], p[ic], sign)) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out->push_back({corners[ia], corners[ib], corners[ic]});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) {
      std::vector<uint32_t> rest(ring.size());
      for (size_t j = 0; j < ring.size(); ++j) rest[j] = corners[ring[j]];
      fan(rest, out);
      return PolygonSplit::kFanFallback;
    }
  }
  out->push_back({corners[ring[0]], corners[ring[1]], corners[ring[2]]});
  return PolygonSplit::kEarClipping;
}

}  // namespace semiwave
