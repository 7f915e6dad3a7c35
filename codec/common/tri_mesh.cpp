#include "codec/common/tri_mesh.h"

#include <algorithm>

namespace semiwave {

BoundingBox bounding_box(const std::vector<Vec3>& positions) {
  BoundingBox box;
  if (positions.empty()) return box;
  box.min = box.max = positions.front();
  for (const Vec3& p : positions) {
    for (int i = 0; i < 3; ++i) {
      box.min[i] = std::min(box.min[i], p[i]);
      box.max[i] = std::max(box.max[i], p[i]);
    }
  }
  return box;
}

Vec3 triangle_normal_unnormalized(const TriMesh& mesh, const Triangle& t) {
  const Vec3& a = mesh.positions[t[0]];
  return cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a);
}

double triangle_area(const TriMesh& mesh, const Triangle& t) {
  return 0.5 * norm(triangle_normal_unnormalized(mesh, t));
}

double surface_area(const TriMesh& mesh) {
  double area = 0.0;
  for (const Triangle& t : mesh.triangles) area += triangle_area(mesh, t);
  return area;
}

}  // namespace semiwave
