// A point of the base domain: a base face and a position in its canonical triangle.
// Corner k of base triangle f sits at c0 = (0,0), c1 = (1,0), c2 = (0,1); the point has
// barycentric coordinates (1 - u - v, u, v). Shared by the encoder and the decoder.
#pragma once

#include <cstdint>

namespace semiwave {

struct DomainPoint {
  uint32_t face = 0;
  double u = 0.0, v = 0.0;
};

}  // namespace semiwave
