// Boundary maps: the boundary loop onto a convex polygon or a circle, chord-length spaced.
#include "codec/encoder/param/boundary_map.h"

#include <algorithm>
#include <cmath>

#include "codec/encoder/param/parameterize.h"

namespace semiwave::param {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

// Parameters in [0, 1] of loop vertices first..last (cyclic, inclusive) by chord length;
// evenly spaced when the chain has zero length.
std::vector<double> chord_parameters(const std::vector<Vec3>& positions,
                                     const std::vector<uint32_t>& loop, size_t first,
                                     size_t count) {
  std::vector<double> t(count + 1, 0.0);
  const size_t n = loop.size();
  for (size_t k = 1; k <= count; ++k) {
    t[k] =
        t[k - 1] + distance(positions[loop[(first + k - 1) % n]], positions[loop[(first + k) % n]]);
  }
  const double total = t[count];
  for (size_t k = 0; k <= count; ++k) {
    t[k] = total > 0.0 ? t[k] / total : static_cast<double>(k) / static_cast<double>(count);
  }
  return t;
}

}  // namespace

FixedBoundary map_boundary_to_polygon(const std::vector<Vec3>& positions,
                                      const std::vector<uint32_t>& loop,
                                      const std::vector<size_t>& corners,
                                      const std::vector<Vec2>& polygon) {
  const size_t n = loop.size();
  const size_t r = corners.size();
  if (r < 3 || polygon.size() != r || n < r) return {};
  // Corners must be in cyclic order: the cyclic gaps sum to exactly one turn of the loop.
  size_t turn = 0;
  for (size_t i = 0; i < r; ++i) {
    if (corners[i] >= n) return {};
    const size_t gap = (corners[(i + 1) % r] + n - corners[i]) % n;
    if (gap == 0) return {};
    turn += gap;
  }
  if (turn != n) return {};
  for (uint32_t v : loop) {
    if (v >= positions.size()) return {};
  }

  FixedBoundary fixed;
  fixed.vertices.reserve(n);
  fixed.uv.reserve(n);
  for (size_t i = 0; i < r; ++i) {
    const size_t count = (corners[(i + 1) % r] + n - corners[i]) % n;
    const std::vector<double> t = chord_parameters(positions, loop, corners[i], count);
    const Vec2 a = polygon[i], b = polygon[(i + 1) % r];
    for (size_t k = 0; k < count; ++k) {  // the side's end corner is the next side's start
      fixed.vertices.push_back(loop[(corners[i] + k) % n]);
      fixed.uv.push_back(k == 0 ? a : (1.0 - t[k]) * a + t[k] * b);
    }
  }
  return fixed;
}

FixedBoundary map_boundary_to_circle(const std::vector<Vec3>& positions,
                                     const std::vector<uint32_t>& loop) {
  const size_t n = loop.size();
  for (uint32_t v : loop) {
    if (v >= positions.size()) return {};
  }
  if (n < 3) return {};
  const std::vector<double> t = chord_parameters(positions, loop, 0, n);
  FixedBoundary fixed;
  fixed.vertices = loop;
  fixed.uv.resize(n);
  for (size_t k = 0; k < n; ++k) {
    const double angle = kTwoPi * t[k];
    fixed.uv[k] = {std::cos(angle), std::sin(angle)};
  }
  return fixed;
}

std::vector<size_t> corners_by_arclength(const std::vector<Vec3>& positions,
                                         const std::vector<uint32_t>& loop, size_t count) {
  const size_t n = loop.size();
  std::vector<size_t> corners;
  if (count == 0 || n < count) return corners;
  const std::vector<double> t = chord_parameters(positions, loop, 0, n);
  corners.push_back(0);
  size_t k = 0;
  for (size_t c = 1; c < count; ++c) {
    const double target = static_cast<double>(c) / static_cast<double>(count);
    // First vertex at or past the target, but leave room for the remaining corners.
    k = std::max(k + 1, corners.back() + 1);
    while (k < n - (count - c) && t[k] < target) ++k;
    // The vertex just before may be closer to the target.
    if (k > corners.back() + 1 && target - t[k - 1] < t[k] - target) --k;
    corners.push_back(k);
  }
  return corners;
}

std::vector<Vec2> regular_polygon(size_t corners, double start_angle) {
  std::vector<Vec2> polygon(corners);
  for (size_t i = 0; i < corners; ++i) {
    const double angle =
        start_angle + kTwoPi * static_cast<double>(i) / static_cast<double>(corners);
    polygon[i] = {std::cos(angle), std::sin(angle)};
  }
  return polygon;
}

std::vector<Vec2> unit_square() { return {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}}; }

FixedBoundary map_boundary_to_shape(const std::vector<Vec3>& positions,
                                    const std::vector<uint32_t>& loop, BoundaryShape shape) {
  if (shape == BoundaryShape::kCircle) return map_boundary_to_circle(positions, loop);
  const size_t corners = shape == BoundaryShape::kTriangle ? 3 : 4;
  if (loop.size() < corners) return {};
  return map_boundary_to_polygon(positions, loop, corners_by_arclength(positions, loop, corners),
                                 corners == 3 ? regular_polygon(3) : unit_square());
}

}  // namespace semiwave::param
