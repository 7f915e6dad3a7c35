// repair_mesh: every defect class on small exact meshes (exact counts, validity, surface area
// preserved), order preservation, errors, and real meshes (bunny00 untouched, cow's pinch
// kept apart).
#include "codec/encoder/mesh/mesh_repair.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/mesh/mesh_report.h"
#include "tests/support/procedural_meshes.h"
#include "tests/support/test_data.h"

namespace semiwave {
namespace {

constexpr double kPi = 3.14159265358979323846;

TriMesh soup(std::vector<Vec3> positions, std::vector<Triangle> triangles) {
  TriMesh m;
  m.positions = std::move(positions);
  m.triangles = std::move(triangles);
  return m;
}

double signed_volume(const TriMesh& m) {
  double v = 0.0;
  for (const Triangle& t : m.triangles) {
    v += dot(m.positions[t[0]], cross(m.positions[t[1]], m.positions[t[2]])) / 6.0;
  }
  return v;
}

// Repairs, and checks what holds for every repair: the output is valid for the codec, the
// report's counts add up, and the surface area is `area` (the input's, without the dropped
// duplicate and degenerate faces).
TriMesh repaired(const TriMesh& in, RepairReport& r, double area) {
  Result<TriMesh> out = repair_mesh(in, &r);
  INFO(out.status().to_string());
  REQUIRE(out.is_ok());
  const TriMesh& m = out.value();
  const Status valid = validate_for_codec(compute_mesh_report(m));
  INFO(valid.to_string());
  CHECK(valid.is_ok());
  CHECK(r.input_vertices == in.vertex_count());
  CHECK(r.input_faces == in.face_count());
  CHECK(r.output_vertices == m.vertex_count());
  CHECK(r.output_faces == m.face_count());
  CHECK(r.output_vertices == r.input_vertices - r.duplicate_vertices_welded -
                                 r.unreferenced_vertices_dropped + r.vertices_added_by_splitting +
                                 r.boundary_joining_edges_split);
  CHECK(r.output_faces == r.input_faces - r.invalid_faces_dropped - r.degenerate_faces_dropped -
                              r.duplicate_faces_dropped + 2 * r.boundary_joining_edges_split);
  CHECK(surface_area(m) == Approx(area).epsilon(1e-12));
  return std::move(out).value();
}

// Every count except those named is zero.
void check_only(const RepairReport& r, std::initializer_list<const size_t*> nonzero) {
  const size_t* all[] = {&r.invalid_faces_dropped,       &r.degenerate_faces_dropped,
                         &r.duplicate_vertices_welded,   &r.duplicate_vertices_kept,
                         &r.duplicate_faces_dropped,     &r.unreferenced_vertices_dropped,
                         &r.non_manifold_edges_split,    &r.non_manifold_vertices_split,
                         &r.vertices_added_by_splitting, &r.non_orientable_edges_cut,
                         &r.components_reoriented,       &r.faces_flipped,
                         &r.boundary_joining_edges_split};
  for (const size_t* count : all) {
    if (std::find(nonzero.begin(), nonzero.end(), count) == nonzero.end()) CHECK(*count == 0);
  }
}

TEST_CASE("repair: a valid mesh comes back identical", "[mesh_repair]") {
  for (const TriMesh& m : {test::icosphere(2), test::torus(12, 6), test::planar_grid(5, 4)}) {
    RepairReport r;
    const TriMesh out = repaired(m, r, surface_area(m));
    CHECK_FALSE(r.changed());
    check_only(r, {});
    CHECK(repair_summary(r) == "nothing to repair");
    CHECK(out.positions == m.positions);
    CHECK(out.triangles == m.triangles);
  }
}

TEST_CASE("repair: a bow tie's shared vertex is split", "[mesh_repair]") {
  const TriMesh bow =
      soup({{0, 0, 0}, {1, 1, 0}, {1, -1, 0}, {-1, 1, 0}, {-1, -1, 0}}, {{0, 2, 1}, {0, 3, 4}});
  REQUIRE(compute_mesh_report(bow).non_manifold_vertices == 1);
  RepairReport r;
  const TriMesh out = repaired(bow, r, surface_area(bow));
  CHECK(r.non_manifold_vertices_split == 1);
  CHECK(r.vertices_added_by_splitting == 1);
  check_only(r, {&r.non_manifold_vertices_split, &r.vertices_added_by_splitting});
  // The first fan keeps vertex 0, the copy is appended.
  REQUIRE(out.vertex_count() == 6);
  CHECK(out.positions[5] == bow.positions[0]);
  CHECK(out.triangles[0] == Triangle{0, 2, 1});
  CHECK(out.triangles[1] == Triangle{5, 3, 4});
  CHECK(repair_summary(r) == "1 vertices split (+1 copies)");
}

TEST_CASE("repair: two tetrahedra sharing a vertex", "[mesh_repair]") {
  // Outward tetrahedra (0, 1, 2, 3) and (0, 4, 5, 6), touching at the origin.
  const TriMesh two = soup(
      {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}},
      {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 4, 5}, {0, 6, 4}, {0, 5, 6}, {4, 6, 5}});
  REQUIRE(signed_volume(soup(two.positions, {two.triangles.begin(), two.triangles.begin() + 4})) >
          0);
  RepairReport r;
  const TriMesh out = repaired(two, r, surface_area(two));
  CHECK(r.non_manifold_vertices_split == 1);
  CHECK(r.vertices_added_by_splitting == 1);
  check_only(r, {&r.non_manifold_vertices_split, &r.vertices_added_by_splitting});
  CHECK(compute_mesh_report(out).components.size() == 2);
  CHECK(signed_volume(out) == Approx(signed_volume(two)));
}

TEST_CASE("repair: a book of three pages on one edge", "[mesh_repair]") {
  const TriMesh book = soup({{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}},
                            {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
  REQUIRE(compute_mesh_report(book).non_manifold_edges == 1);
  RepairReport r;
  const TriMesh out = repaired(book, r, surface_area(book));
  CHECK(r.non_manifold_edges_split == 1);
  CHECK(r.non_manifold_vertices_split == 2);
  CHECK(r.vertices_added_by_splitting == 2);
  check_only(r, {&r.non_manifold_edges_split, &r.non_manifold_vertices_split,
                 &r.vertices_added_by_splitting});
  // Pages 0 and 1 run the edge in opposite directions and stay glued; page 2 gets its own edge.
  CHECK(out.triangles[0] == Triangle{0, 1, 2});
  CHECK(out.triangles[1] == Triangle{1, 0, 3});
  CHECK(out.triangles[2] == Triangle{5, 6, 4});
  CHECK(out.positions[5] == book.positions[0]);
  CHECK(out.positions[6] == book.positions[1]);
}

TEST_CASE("repair: mis-oriented closed meshes are oriented outward", "[mesh_repair]") {
  const TriMesh sphere = test::icosphere(2);
  REQUIRE(signed_volume(sphere) > 0);
  SECTION("some faces flipped") {
    TriMesh bad = sphere;
    for (uint32_t f : {3u, 10u, 17u, 40u, 41u, 300u})
      std::swap(bad.triangles[f][1], bad.triangles[f][2]);
    REQUIRE_FALSE(validate_for_codec(compute_mesh_report(bad)).is_ok());
    RepairReport r;
    const TriMesh out = repaired(bad, r, surface_area(sphere));
    CHECK(r.faces_flipped == 6);
    CHECK(r.components_reoriented == 1);
    check_only(r, {&r.faces_flipped, &r.components_reoriented});
    CHECK(out.positions == sphere.positions);
    CHECK(out.triangles == sphere.triangles);  // flipped back (corners 1 and 2 swapped)
  }
  SECTION("everything inside out") {
    TriMesh inverted = sphere;
    for (Triangle& t : inverted.triangles) std::swap(t[1], t[2]);
    REQUIRE(validate_for_codec(compute_mesh_report(inverted)).is_ok());
    RepairReport r;
    const TriMesh out = repaired(inverted, r, surface_area(sphere));
    CHECK(r.faces_flipped == sphere.face_count());
    CHECK(r.components_reoriented == 1);
    CHECK(signed_volume(out) > 0);
    CHECK(out.triangles == sphere.triangles);
  }
  SECTION("an open mesh keeps its majority winding") {
    TriMesh grid = test::planar_grid(4, 4);
    std::swap(grid.triangles[5][1], grid.triangles[5][2]);
    RepairReport r;
    const TriMesh out = repaired(grid, r, surface_area(grid));
    CHECK(r.faces_flipped == 1);
    CHECK(out.triangles == test::planar_grid(4, 4).triangles);
  }
}

TEST_CASE("repair: a Moebius band is cut so that it can be oriented", "[mesh_repair]") {
  // A band of 12 quads with a half twist: vertex 2i is at the bottom, 2i + 1 at the top of
  // rung i, and the last quad joins rung 11 to rung 0 upside down.
  constexpr int kRungs = 12;
  TriMesh band;
  for (int i = 0; i < kRungs; ++i) {
    const double a = 2 * kPi * i / kRungs, twist = a / 2;
    const Vec3 centre{std::cos(a), std::sin(a), 0};
    const Vec3 across{std::cos(twist) * std::cos(a), std::cos(twist) * std::sin(a),
                      std::sin(twist)};
    band.positions.push_back(centre - 0.3 * across);
    band.positions.push_back(centre + 0.3 * across);
  }
  for (uint32_t i = 0; i < kRungs; ++i) {
    const uint32_t b = 2 * i, t = b + 1;
    const bool last = i + 1 == kRungs;
    const uint32_t nb = last ? 1 : b + 2, nt = last ? 0 : b + 3;
    band.triangles.push_back({b, nb, nt});
    band.triangles.push_back({b, nt, t});
  }
  REQUIRE_FALSE(validate_for_codec(compute_mesh_report(band)).is_ok());
  RepairReport r;
  const TriMesh out = repaired(band, r, surface_area(band));
  CHECK(r.non_orientable_edges_cut == 1);
  CHECK(r.non_manifold_vertices_split == 2);  // the cut edge's two ends, both on the boundary
  CHECK(r.vertices_added_by_splitting == 2);
  CHECK(r.non_manifold_edges_split == 0);
  CHECK(compute_mesh_report(out).boundary_loops == 1);  // a disc now
}

TEST_CASE("repair: degenerate, duplicate and out-of-range faces, unreferenced vertices",
          "[mesh_repair]") {
  const TriMesh grid = test::planar_grid(4, 4);  // vertices j * 5 + i
  TriMesh bad = grid;
  bad.positions.push_back({2, 0, 0});          // 25: on the line of row 0, used only by a sliver
  bad.positions.push_back({9, 9, 9});          // 26: used by nothing
  bad.positions.push_back({-9, 9, 9});         // 27: used by nothing
  bad.triangles.push_back({0, 0, 6});          // repeated vertex
  bad.triangles.push_back({0, 1, 2});          // collinear: zero area
  bad.triangles.push_back({2, 3, 25});         // collinear again (25 is beyond 4)
  bad.triangles.push_back(grid.triangles[3]);  // duplicate
  bad.triangles.push_back({grid.triangles[7][0], grid.triangles[7][2], grid.triangles[7][1]});
  bad.triangles.push_back({1, 2, 99});  // out of range
  RepairReport r;
  const TriMesh out = repaired(bad, r, surface_area(grid));
  CHECK(r.degenerate_faces_dropped == 3);
  CHECK(r.duplicate_faces_dropped == 2);
  CHECK(r.invalid_faces_dropped == 1);
  CHECK(r.unreferenced_vertices_dropped == 3);
  check_only(r, {&r.degenerate_faces_dropped, &r.duplicate_faces_dropped, &r.invalid_faces_dropped,
                 &r.unreferenced_vertices_dropped});
  CHECK(out.positions == grid.positions);
  CHECK(out.triangles == grid.triangles);
}

TEST_CASE("repair: a triangle soup is welded", "[mesh_repair]") {
  // A unit cube as 12 separate triangles (36 vertices, as in STL).
  TriMesh cube;
  for (int i = 0; i < 8; ++i) {
    cube.positions.push_back({double(i & 1), double(i >> 1 & 1), double(i >> 2)});
  }
  cube.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  TriMesh stl;
  for (const Triangle& t : cube.triangles) {
    const auto v = static_cast<uint32_t>(stl.positions.size());
    for (uint32_t c : t) stl.positions.push_back(cube.positions[c]);
    stl.triangles.push_back({v, v + 1, v + 2});
  }
  RepairReport r;
  const TriMesh out = repaired(stl, r, 6.0);
  CHECK(r.duplicate_vertices_welded == 28);
  check_only(r, {&r.duplicate_vertices_welded});
  CHECK(out.vertex_count() == 8);
  CHECK(compute_mesh_report(out).genus == 0);
  CHECK(signed_volume(out) == Approx(1.0));
}

TEST_CASE("repair: a pinch between two fans at one position stays apart", "[mesh_repair]") {
  // The bow tie, but with the shared vertex given twice (5 = 0): welding would pinch.
  const TriMesh bow = soup({{0, 0, 0}, {1, 1, 0}, {1, -1, 0}, {-1, 1, 0}, {-1, -1, 0}, {0, 0, 0}},
                           {{0, 2, 1}, {5, 3, 4}});
  RepairReport r;
  const TriMesh out = repaired(bow, r, surface_area(bow));
  CHECK(r.duplicate_vertices_kept == 1);
  check_only(r, {&r.duplicate_vertices_kept});
  CHECK_FALSE(r.changed());
  CHECK(out.triangles == bow.triangles);
}

TEST_CASE("repair: two boundary loops joined by one interior edge", "[mesh_repair]") {
  // An 8 x 8 grid with two one-triangle holes, the upper triangles of cells (2, 2) and (4, 4):
  // the diagonal from (3, 3) to (4, 4) joins them.
  TriMesh grid = test::planar_grid(8, 8);
  const auto upper = [](int i, int j) { return static_cast<size_t>(2 * (j * 8 + i) + 1); };
  const double full_area = surface_area(grid);
  grid.triangles.erase(grid.triangles.begin() + static_cast<std::ptrdiff_t>(upper(4, 4)));
  grid.triangles.erase(grid.triangles.begin() + static_cast<std::ptrdiff_t>(upper(2, 2)));
  REQUIRE(compute_mesh_report(grid).boundary_loops == 3);
  RepairReport r;
  const TriMesh out = repaired(grid, r, full_area - 2 * (0.5 / 64));
  CHECK(r.boundary_joining_edges_split == 1);
  check_only(r, {&r.boundary_joining_edges_split});
  REQUIRE(out.vertex_count() == grid.vertex_count() + 1);
  const Vec3 midpoint = out.positions.back();
  CHECK(midpoint.x == 3.5 / 8);
  CHECK(midpoint.y == 3.5 / 8);
  CHECK(compute_mesh_report(out).boundary_loops == 3);
}

TEST_CASE("repair: errors", "[mesh_repair]") {
  RepairReport r;
  Result<TriMesh> out = repair_mesh(TriMesh{}, &r);
  CHECK(out.status().code() == StatusCode::kInvalidMesh);
  CHECK(out.status().message().find("no faces") != std::string::npos);

  out = repair_mesh(soup({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{0, 1, 2}, {0, 0, 1}}), &r);
  CHECK(out.status().code() == StatusCode::kInvalidMesh);
  CHECK(out.status().message().find("all 2 faces are degenerate") != std::string::npos);

  out = repair_mesh(soup({{0, 0, 0}, {1, 0, 0}, {std::nan(""), 0, 0}}, {{0, 1, 2}}), &r);
  CHECK(out.status().code() == StatusCode::kInvalidArgument);
}

TEST_CASE("repair: real meshes", "[mesh_repair][real]") {
  SECTION("bunny00 comes out unchanged") {
    const Result<TriMesh> bunny = read_mesh(test::real_mesh("bunny00.off"));
    REQUIRE(bunny.is_ok());
    RepairReport r;
    const TriMesh out = repaired(bunny.value(), r, surface_area(bunny.value()));
    CHECK_FALSE(r.changed());
    CHECK(out.positions == bunny.value().positions);
    CHECK(out.triangles == bunny.value().triangles);
  }
  SECTION("cow: the two vertices at one position in separate fans stay apart") {
    MeshReadReport read;
    RepairReport r;
    const Result<TriMesh> cow = read_mesh(test::real_mesh("cow.off"));
    REQUIRE(cow.is_ok());
    const Result<TriMesh> out = read_mesh_for_codec(test::real_mesh("cow.off"), &read, &r);
    REQUIRE(out.is_ok());
    CHECK(read.duplicate_vertices_kept == 1);
    CHECK(r.duplicate_vertices_kept == 1);
    CHECK_FALSE(r.changed());
    CHECK(out.value().positions == cow.value().positions);
    CHECK(out.value().triangles == cow.value().triangles);
  }
  SECTION("every dev mesh is valid after repair") {
    for (const char* name : {"elephant.off", "knot1.off", "mushroom.off", "ChineseDragon-10kv.off",
                             "bones.off", "fandisk.off", "camel.off"}) {
      INFO(name);
      const Result<TriMesh> in = read_mesh(test::real_mesh(name));
      REQUIRE(in.is_ok());
      RepairReport r;
      repaired(in.value(), r, surface_area(in.value()));
    }
  }
}

}  // namespace
}  // namespace semiwave
