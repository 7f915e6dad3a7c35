#include "codec/encoder/remesh/remesh_quality.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace semiwave {

TriangleQuality triangle_quality(const TriMesh& mesh) {
  TriangleQuality q;
  if (mesh.triangles.empty()) return q;
  constexpr double kDegrees = 180.0 / 3.14159265358979323846;
  std::vector<double> min_angles;
  min_angles.reserve(mesh.triangles.size());
  double sum = 0.0, sum_squares = 0.0;
  size_t edges = 0;
  for (const Triangle& t : mesh.triangles) {
    double smallest = 180.0;
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = mesh.positions[t[k]];
      const Vec3 e1 = mesh.positions[t[(k + 1) % 3]] - p;
      const Vec3 e2 = mesh.positions[t[(k + 2) % 3]] - p;
      const double angle = std::atan2(norm(cross(e1, e2)), dot(e1, e2)) * kDegrees;
      smallest = std::min(smallest, angle);
      const double length = norm(e1);
      sum += length;
      sum_squares += length * length;
      ++edges;
    }
    min_angles.push_back(smallest);
  }
  const size_t p05 = min_angles.size() / 20;
  std::nth_element(min_angles.begin(), min_angles.begin() + p05, min_angles.end());
  q.min_angle_p05_degrees = min_angles[p05];
  q.min_angle_degrees = *std::min_element(min_angles.begin(), min_angles.end());
  const double mean = sum / static_cast<double>(edges);
  const double variance = std::max(0.0, sum_squares / static_cast<double>(edges) - mean * mean);
  q.edge_length_cv = mean > 0 ? std::sqrt(variance) / mean : 0.0;
  return q;
}

}  // namespace semiwave
