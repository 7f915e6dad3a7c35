#include <cmath>

#include "codec/encoder/param/weights.h"

namespace semiwave::param {

bool mean_value_weights(const Vec3& center, const std::vector<Vec3>& ring,
                        std::vector<double>* weights) {
  const size_t d = ring.size();
  if (d < 3) return false;
  std::vector<Vec3> unit(d);
  std::vector<double> length(d);
  for (size_t k = 0; k < d; ++k) {
    const Vec3 e = ring[k] - center;
    length[k] = norm(e);
    if (!(length[k] > 0.0)) return false;  // zero-length edge: 1 / |e| undefined
    unit[k] = (1.0 / length[k]) * e;
  }
  // tan(a/2) = |a x b| / (1 + a . b) for unit a, b: no acos, accurate for small angles.
  std::vector<double> half_tan(d);
  for (size_t k = 0; k < d; ++k) {
    const Vec3& a = unit[k];
    const Vec3& b = unit[(k + 1) % d];
    const double denominator = 1.0 + dot(a, b);
    if (!(denominator > 1e-14)) return false;  // a straight (pi) angle: tan(pi/2)
    half_tan[k] = norm(cross(a, b)) / denominator;
  }
  weights->resize(d);
  double sum = 0.0;
  for (size_t k = 0; k < d; ++k) {
    const double w = (half_tan[(k + d - 1) % d] + half_tan[k]) / length[k];
    (*weights)[k] = w;
    sum += w;
  }
  if (!(sum > 0.0) || !std::isfinite(sum)) return false;
  for (size_t k = 0; k < d; ++k) {
    (*weights)[k] /= sum;
    if (!((*weights)[k] > 0.0)) return false;  // both adjacent angles zero
  }
  return true;
}

}  // namespace semiwave::param
