// Helpers shared by the param tests: a small OFF reader (so the tests do not depend on the mesh
// I/O module's progress) and the fixed boundary of a mesh at its own positions.
#pragma once

#include <catch2/catch.hpp>
#include <fstream>
#include <string>
#include <vector>

#include "codec/common/halfedge.h"
#include "codec/common/tri_mesh.h"
#include "codec/encoder/param/parameterize.h"

namespace semiwave::test {

// Reads a triangle OFF file (the real test meshes); fails the test on anything else.
inline TriMesh read_off(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::string magic;
  in >> magic;
  REQUIRE(magic == "OFF");
  size_t nv = 0, nf = 0, ne = 0;
  in >> nv >> nf >> ne;
  TriMesh mesh;
  mesh.positions.resize(nv);
  for (Vec3& p : mesh.positions) in >> p.x >> p.y >> p.z;
  mesh.triangles.resize(nf);
  bool all_triangles = true;
  for (Triangle& t : mesh.triangles) {
    int corners = 0;
    in >> corners >> t[0] >> t[1] >> t[2];
    all_triangles = all_triangles && corners == 3;
  }
  REQUIRE(all_triangles);
  REQUIRE(in.good());
  return mesh;
}

// Every boundary vertex fixed at its own (x, y).
inline param::FixedBoundary boundary_at_own_positions(const TriMesh& mesh) {
  auto adjacency = HalfedgeConnectivity::build(mesh.vertex_count(), mesh.triangles);
  REQUIRE(adjacency.is_ok());
  param::FixedBoundary fixed;
  for (uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    if (adjacency.value().is_boundary_vertex(v)) {
      fixed.vertices.push_back(v);
      fixed.uv.push_back({mesh.positions[v].x, mesh.positions[v].y});
    }
  }
  return fixed;
}

// The boundary loop of a disc patch (fails the test unless there is exactly one).
inline std::vector<uint32_t> single_boundary_loop(const TriMesh& mesh) {
  auto adjacency = HalfedgeConnectivity::build(mesh.vertex_count(), mesh.triangles);
  REQUIRE(adjacency.is_ok());
  auto loops = adjacency.value().boundary_loops();
  REQUIRE(loops.size() == 1);
  return loops[0];
}

}  // namespace semiwave::test
