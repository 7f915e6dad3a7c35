// How well each diagonal of a base edge's diamond lets the flat base triangles fit the surface
// under them. Level 0 of the remesh is those triangles, so a diagonal across a crease or a
// saddle the other diagonal follows costs level 0 (and every prediction from it) accuracy.
#pragma once

#include <array>
#include <vector>

#include "codec/common/vec3.h"

namespace semiwave::base_domain {

// Sums, over the surface points `xyz` of the diamond (its patch's vertices), the squared
// distance to the nearer of the diamond's two flat triangles: with the current diagonal A-B
// (triangles A, B, C and B, A, D) and with the other one D-C (A, D, C and D, B, C).
// corners: A, D, B, C, the diamond's corners in counter-clockwise order.
struct DiamondFit {
  double current = 0, flipped = 0;
};
DiamondFit diamond_fit(const std::vector<Vec3>& xyz, const std::array<Vec3, 4>& corners);

}  // namespace semiwave::base_domain
