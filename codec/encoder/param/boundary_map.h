// Helpers for building a FixedBoundary (the maps themselves are declared in parameterize.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "codec/common/vec3.h"
#include "codec/encoder/param/parameterize.h"

namespace semiwave::param {

// `count` indices into `loop` spaced as evenly as possible by 3D arclength, starting at loop[0];
// strictly increasing. Precondition: loop.size() >= count >= 1.
std::vector<size_t> corners_by_arclength(const std::vector<Vec3>& positions,
                                         const std::vector<uint32_t>& loop, size_t count);

// Regular convex polygon with `corners` corners inscribed in the unit circle, ccw, first corner at
// angle `start_angle`. 3 gives an equilateral triangle, 4 a square standing on a corner (rhombus).
std::vector<Vec2> regular_polygon(size_t corners, double start_angle = 0.0);

// The axis-aligned unit square [0,1]^2, ccw from (0,0).
std::vector<Vec2> unit_square();

// The three boundaries of `semiwave param --boundary`: the unit circle; the regular triangle
// (regular_polygon(3)) or the unit square with corners at boundary vertices spaced evenly by
// arclength (corners_by_arclength). Empty when the loop is too short for the shape.
enum class BoundaryShape { kCircle, kTriangle, kSquare };
FixedBoundary map_boundary_to_shape(const std::vector<Vec3>& positions,
                                    const std::vector<uint32_t>& loop, BoundaryShape shape);

}  // namespace semiwave::param
