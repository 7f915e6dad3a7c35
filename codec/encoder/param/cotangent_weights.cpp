#include <algorithm>
#include <cmath>

#include "codec/encoder/param/weights.h"

namespace semiwave::param {
namespace {

// Cotangent of the angle at `apex` between the edges to a and b. Symmetric in (a, b) bit-exactly:
// dot and |cross| are computed from the same two vectors in either order.
double cotangent(const Vec3& apex, const Vec3& a, const Vec3& b) {
  const Vec3 u = a - apex;
  const Vec3 v = b - apex;
  const double cos_part = dot(u, v);
  const double sin_part = norm(cross(u, v));
  if (!(norm(u) > 0.0) || !(norm(v) > 0.0)) return 0.0;  // zero-length edge: no contribution
  if (!(sin_part > 0.0)) return cos_part >= 0.0 ? kMaxCotangent : -kMaxCotangent;
  return std::clamp(cos_part / sin_part, -kMaxCotangent, kMaxCotangent);
}

}  // namespace

bool cotangent_weights(const Vec3& center, const std::vector<Vec3>& ring,
                       std::vector<double>* weights) {
  const size_t d = ring.size();
  weights->assign(d, 0.0);
  for (size_t k = 0; k < d; ++k) {
    const Vec3& previous = ring[(k + d - 1) % d];
    const Vec3& next = ring[(k + 1) % d];
    // Angles opposite edge (center, ring[k]) in triangles (center, previous, k) and (center, k,
    // next).
    const double cot_alpha = cotangent(previous, center, ring[k]);
    const double cot_beta = cotangent(next, center, ring[k]);
    (*weights)[k] = cot_alpha + cot_beta;
  }
  return true;
}

}  // namespace semiwave::param
