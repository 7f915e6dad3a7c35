#include "codec/encoder/param/weights.h"

namespace semiwave::param {

bool uniform_weights(const Vec3& /*center*/, const std::vector<Vec3>& ring,
                     std::vector<double>* weights) {
  weights->assign(ring.size(), ring.empty() ? 0.0 : 1.0 / static_cast<double>(ring.size()));
  return !ring.empty();
}

}  // namespace semiwave::param
