// Distortion of a planar parameterization of a triangle patch.
#pragma once

#include <cstddef>
#include <vector>

#include "codec/common/tri_mesh.h"
#include "codec/common/vec3.h"

namespace semiwave::param {

struct Distortion {
  size_t flipped = 0;       // triangles with uv area <= 0 (negatively oriented or degenerate)
  double angle_mean = 0.0;  // mean |angle3D - angle2D| over all corners, radians
  double angle_max = 0.0;   // max of the same, radians
  // L2 stretch (Sander, Snyder, Gortler, Hoppe 2001): sqrt(sum A3D (G^2 + g^2) / 2 / sum A3D)
  // over the non-flipped triangles (G, g: singular values of the uv -> 3D Jacobian), after the uv
  // are scaled so their total area equals the 3D area: an isometry gives exactly 1, anything
  // else > 1. 0 when no triangle has positive area in both.
  double stretch_l2 = 0.0;
};

// Preconditions: uv.size() == positions.size(); triangle indices in range. Zero-length edges
// give zero angles (no NaN); zero-area 3D triangles carry no weight in the stretch.
Distortion measure_distortion(const std::vector<Vec3>& positions,
                              const std::vector<Triangle>& triangles, const std::vector<Vec2>& uv);

}  // namespace semiwave::param
