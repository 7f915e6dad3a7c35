// compute_mesh_report / validate_for_codec on exact procedural meshes and broken soups.
#include "codec/encoder/mesh/mesh_report.h"

#include <catch2/catch.hpp>
#include <string>

#include "tests/support/procedural_meshes.h"

namespace semiwave {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TriMesh soup(std::vector<Vec3> positions, std::vector<Triangle> triangles) {
  TriMesh m;
  m.positions = std::move(positions);
  m.triangles = std::move(triangles);
  return m;
}

TEST_CASE("closed surfaces: Euler characteristic and genus", "[mesh_report]") {
  const MeshReport sphere = compute_mesh_report(test::icosphere(2));
  CHECK(sphere.faces == 320);
  CHECK(sphere.edges == 480);
  CHECK(sphere.euler_characteristic == 2);
  CHECK(sphere.genus == 0);
  CHECK(sphere.boundary_loops == 0);
  CHECK(sphere.is_manifold());
  CHECK(sphere.bbox_diagonal == Approx(2.0 * std::sqrt(3.0)).epsilon(0.1));

  const MeshReport torus = compute_mesh_report(test::torus(16, 8));
  CHECK(torus.euler_characteristic == 0);
  CHECK(torus.genus == 1);
  CHECK(validate_for_codec(torus).is_ok());
}

TEST_CASE("components and boundary loops are counted per component", "[mesh_report]") {
  // A torus next to a disc (planar grid), in one mesh.
  TriMesh both = test::torus(10, 6);
  const TriMesh grid = test::planar_grid(4, 3);
  const auto offset = static_cast<uint32_t>(both.positions.size());
  for (const Vec3& p : grid.positions) both.positions.push_back(p + Vec3{5, 0, 0});
  for (const Triangle& t : grid.triangles) {
    both.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  const MeshReport r = compute_mesh_report(both);
  REQUIRE(r.components.size() == 2);
  CHECK(r.components[0].genus == 1);
  CHECK(r.components[0].boundary_loops == 0);
  CHECK(r.components[1].genus == 0);
  CHECK(r.components[1].boundary_loops == 1);
  CHECK(r.components[1].euler_characteristic == 1);
  CHECK(r.components[1].faces == grid.face_count());
  CHECK(r.boundary_edges == 2 * (4 + 3));
  CHECK(r.genus == 1);
  CHECK(validate_for_codec(r).is_ok());
}

TEST_CASE("an annulus has two boundary loops", "[mesh_report]") {
  // A square with a square hole, 8 triangles.
  const TriMesh ring = soup(
      {{0, 0, 0}, {3, 0, 0}, {3, 3, 0}, {0, 3, 0}, {1, 1, 0}, {2, 1, 0}, {2, 2, 0}, {1, 2, 0}},
      {{0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}});
  const MeshReport r = compute_mesh_report(ring);
  CHECK(r.boundary_loops == 2);
  CHECK(r.euler_characteristic == 0);
  CHECK(r.genus == 0);
}

TEST_CASE("three triangles on one edge: a non-manifold edge, named", "[mesh_report]") {
  const TriMesh fin = soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}},
                           {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
  const MeshReport r = compute_mesh_report(fin);
  CHECK(r.non_manifold_edges == 1);
  CHECK(r.first_non_manifold_edge.a == 0);
  CHECK(r.first_non_manifold_edge.b == 1);
  CHECK(r.first_non_manifold_edge.faces == 3);
  const Status s = validate_for_codec(r);
  CHECK(s.code() == StatusCode::kInvalidMesh);
  CHECK(s.message() == "the codec needs 2-manifolds: edge (0, 1) has 3 faces");
}

TEST_CASE("a bow tie: a non-manifold vertex with two fans", "[mesh_report]") {
  const TriMesh bow =
      soup({{0, 0, 0}, {1, 1, 0}, {1, -1, 0}, {-1, 1, 0}, {-1, -1, 0}}, {{0, 2, 1}, {0, 3, 4}});
  const MeshReport r = compute_mesh_report(bow);
  CHECK(r.non_manifold_edges == 0);
  CHECK(r.non_manifold_vertices == 1);
  CHECK(r.first_non_manifold_vertex == 0);
  CHECK(r.fans_at_first_non_manifold_vertex == 2);
  CHECK(r.components.size() == 1);
  CHECK(r.boundary_loops == 2);  // one per fan, as after splitting the vertex
  const Status s = validate_for_codec(r);
  CHECK(s.code() == StatusCode::kInvalidMesh);
  CHECK(contains(s.message(), "the faces around vertex 0 form 2 separate fans"));
  CHECK(count_vertex_fans(bow.vertex_count(), bow.triangles) ==
        std::vector<uint32_t>{2, 1, 1, 1, 1});
}

TEST_CASE("faces disagreeing in orientation make a non-manifold edge", "[mesh_report]") {
  const TriMesh flipped = soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}},
                               {{0, 1, 2}, {1, 2, 3}});  // both run 1 -> 2
  const MeshReport r = compute_mesh_report(flipped);
  CHECK(r.non_manifold_edges == 1);
  CHECK(r.first_non_manifold_edge.inconsistent_orientation);
  CHECK(r.non_manifold_vertices == 0);
  CHECK(contains(validate_for_codec(r).message(), "edge (1, 2) disagree in orientation"));
}

TEST_CASE("degenerate, isolated and empty meshes are refused", "[mesh_report]") {
  TriMesh sliver = test::planar_grid(2, 2);
  // A zero-area triangle glued (consistently oriented) onto the boundary edge (0, 1).
  REQUIRE(sliver.positions[1] == Vec3{0.5, 0, 0});
  sliver.positions.push_back({0.25, 0, 0});
  const auto mid = static_cast<uint32_t>(sliver.positions.size() - 1);
  bool forward = false;  // does the grid's triangle on that edge run 0 -> 1?
  for (const Triangle& t : sliver.triangles) {
    for (int k = 0; k < 3; ++k) forward = forward || (t[k] == 0 && t[(k + 1) % 3] == 1);
  }
  sliver.triangles.push_back(forward ? Triangle{1, 0, mid} : Triangle{0, 1, mid});
  MeshReport r = compute_mesh_report(sliver);
  CHECK(r.degenerate_faces == 1);
  CHECK(r.first_degenerate_face == 8);
  CHECK(contains(validate_for_codec(r).message(), "face 8 has zero area"));

  TriMesh repeated = test::icosphere(0);
  repeated.triangles[3] = {4, 4, 5};
  r = compute_mesh_report(repeated);
  CHECK(r.degenerate_faces == 1);
  CHECK(r.first_degenerate_face == 3);

  TriMesh lonely = test::icosphere(0);
  lonely.positions.push_back({9, 9, 9});
  r = compute_mesh_report(lonely);
  CHECK(r.isolated_vertices == 1);
  CHECK(r.components.size() == 1);
  CHECK(contains(validate_for_codec(r).message(), "vertex 12 belongs to none"));

  r = compute_mesh_report(TriMesh{});
  CHECK(r.faces == 0);
  CHECK(validate_for_codec(r).code() == StatusCode::kInvalidMesh);
  CHECK(contains(validate_for_codec(r).message(), "no faces"));

  TriMesh bad_index = test::icosphere(0);
  bad_index.triangles[0][1] = 99;
  r = compute_mesh_report(bad_index);
  CHECK(r.invalid_indices == 1);
  CHECK(!validate_for_codec(r).is_ok());
}

}  // namespace
}  // namespace semiwave
