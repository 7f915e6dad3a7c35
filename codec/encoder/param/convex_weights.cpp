// The fallback chain shape-preserving -> mean-value -> uniform (see weights.h).
#include "codec/encoder/param/weights.h"

namespace semiwave::param {

bool convex_weights(Weights method, const Vec3& center, const std::vector<Vec3>& ring,
                    std::vector<double>* weights) {
  if (method == Weights::kShapePreserving) {
    if (shape_preserving_weights(center, ring, weights)) return true;
  } else if (method == Weights::kMeanValue) {
    if (mean_value_weights(center, ring, weights)) return true;
  } else if (method == Weights::kUniform) {
    return uniform_weights(center, ring, weights);
  }
  if (method != Weights::kMeanValue && mean_value_weights(center, ring, weights)) return false;
  uniform_weights(center, ring, weights);
  return false;
}

}  // namespace semiwave::param
