// The indexed triangle mesh every stage of Semiwave exchanges.
// Geometry (positions) and connectivity (triangles) only; adjacency lives in
// HalfedgeConnectivity, built on demand, so the type stays trivially copyable data.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "codec/common/vec3.h"

namespace semiwave {

using Triangle = std::array<uint32_t, 3>;  // counter-clockwise seen from outside

struct TriMesh {
  std::vector<Vec3> positions;
  std::vector<Triangle> triangles;

  size_t vertex_count() const { return positions.size(); }
  size_t face_count() const { return triangles.size(); }
};

struct BoundingBox {
  Vec3 min, max;
  double diagonal() const { return norm(max - min); }
};

// Bounding box of all positions; both corners are zero for an empty mesh.
BoundingBox bounding_box(const std::vector<Vec3>& positions);

// Twice the area vector (cross product of two edges) of triangle t.
Vec3 triangle_normal_unnormalized(const TriMesh& mesh, const Triangle& t);
double triangle_area(const TriMesh& mesh, const Triangle& t);
double surface_area(const TriMesh& mesh);

}  // namespace semiwave
