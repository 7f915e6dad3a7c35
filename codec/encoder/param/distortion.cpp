#include "codec/encoder/param/distortion.h"

#include <algorithm>
#include <cmath>

namespace semiwave::param {
namespace {

double angle_3d(const Vec3& apex, const Vec3& a, const Vec3& b) {
  const Vec3 u = a - apex, v = b - apex;
  return std::atan2(norm(cross(u, v)), dot(u, v));
}

double angle_2d(Vec2 apex, Vec2 a, Vec2 b) {
  const Vec2 u = a - apex, v = b - apex;
  return std::atan2(std::abs(cross(u, v)), dot(u, v));
}

}  // namespace

Distortion measure_distortion(const std::vector<Vec3>& positions,
                              const std::vector<Triangle>& triangles, const std::vector<Vec2>& uv) {
  Distortion d;
  double angle_sum = 0.0;
  double area_3d_total = 0.0, area_2d_total = 0.0, stretch_sum = 0.0;
  for (const Triangle& t : triangles) {
    const Vec3 &q1 = positions[t[0]], &q2 = positions[t[1]], &q3 = positions[t[2]];
    const Vec2 p1 = uv[t[0]], p2 = uv[t[1]], p3 = uv[t[2]];
    for (int k = 0; k < 3; ++k) {
      const double e =
          std::abs(angle_3d(positions[t[k]], positions[t[(k + 1) % 3]], positions[t[(k + 2) % 3]]) -
                   angle_2d(uv[t[k]], uv[t[(k + 1) % 3]], uv[t[(k + 2) % 3]]));
      angle_sum += e;
      d.angle_max = std::max(d.angle_max, e);
    }
    const double area_2d = 0.5 * cross(p2 - p1, p3 - p1);
    if (!(area_2d > 0.0)) {
      ++d.flipped;
      continue;
    }
    const double area_3d = 0.5 * norm(cross(q2 - q1, q3 - q1));
    // Sander et al.: partial derivatives of the affine map uv -> 3D.
    const Vec3 ss =
        (1.0 / (2.0 * area_2d)) * (q1 * (p2.y - p3.y) + q2 * (p3.y - p1.y) + q3 * (p1.y - p2.y));
    const Vec3 st =
        (1.0 / (2.0 * area_2d)) * (q1 * (p3.x - p2.x) + q2 * (p1.x - p3.x) + q3 * (p2.x - p1.x));
    stretch_sum += area_3d * 0.5 * (dot(ss, ss) + dot(st, st));
    area_3d_total += area_3d;
    area_2d_total += area_2d;
  }
  if (!triangles.empty()) angle_sum /= 3.0 * static_cast<double>(triangles.size());
  d.angle_mean = angle_sum;
  if (area_3d_total > 0.0 && area_2d_total > 0.0) {
    // Scaling uv by s scales the squared stretch by 1 / s^2; s^2 = area_3d / area_2d.
    d.stretch_l2 = std::sqrt(stretch_sum / area_3d_total * area_2d_total / area_3d_total);
  }
  return d;
}

}  // namespace semiwave::param
