#include "codec/encoder/param/parameterize.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>

#include "codec/common/halfedge.h"
#include "codec/encoder/param/boundary_map.h"
#include "tests/codec/encoder/param/param_test_support.h"
#include "tests/support/procedural_meshes.h"

namespace semiwave {
namespace {

using param::FixedBoundary;
using param::ParamOptions;
using param::Weights;

double max_uv_error(const TriMesh& mesh, const std::vector<Vec2>& uv) {
  double worst = 0.0;
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    worst =
        std::max(worst, std::hypot(uv[v].x - mesh.positions[v].x, uv[v].y - mesh.positions[v].y));
  }
  return worst;
}

// A jittered grid with random flips of convex interior edges: irregular valences (3 to ~9).
TriMesh irregular_planar_mesh(unsigned seed) {
  TriMesh mesh = test::planar_grid(24, 20, 0.3, seed);
  std::mt19937 rng(seed);
  for (int round = 0; round < 3; ++round) {
    auto built = HalfedgeConnectivity::build(mesh.vertex_count(), mesh.triangles);
    REQUIRE(built.is_ok());
    const HalfedgeConnectivity& c = built.value();
    std::vector<char> touched(mesh.triangles.size(), 0);
    for (uint32_t h = 0; h < c.halfedge_count(); ++h) {
      const uint32_t t = c.twin(h);
      if (t == HalfedgeConnectivity::kInvalid || h > t || rng() % 3 != 0) continue;
      const uint32_t f = HalfedgeConnectivity::face(h), g = HalfedgeConnectivity::face(t);
      if (touched[f] || touched[g]) continue;
      const uint32_t a = c.from_vertex(h), b = c.to_vertex(h);
      const uint32_t p = c.to_vertex(HalfedgeConnectivity::next(h));
      const uint32_t q = c.to_vertex(HalfedgeConnectivity::next(t));
      auto area = [&](uint32_t i, uint32_t j, uint32_t k) {
        const Vec3 &x = mesh.positions[i], &y = mesh.positions[j], &z = mesh.positions[k];
        return (y.x - x.x) * (z.y - x.y) - (y.y - x.y) * (z.x - x.x);
      };
      // Flip (a, b) to (p, q) only if both new triangles stay well inside ccw.
      if (area(p, q, b) < 1e-5 || area(q, p, a) < 1e-5) continue;
      mesh.triangles[f] = {p, q, b};
      mesh.triangles[g] = {q, p, a};
      touched[f] = touched[g] = 1;
    }
  }
  return mesh;
}

TEST_CASE("shape-preserving and mean-value weights reproduce a planar jittered grid") {
  const TriMesh grid = test::planar_grid(30, 25, 0.35, 7);
  const FixedBoundary fixed = test::boundary_at_own_positions(grid);
  for (Weights w : {Weights::kShapePreserving, Weights::kMeanValue}) {
    for (param::Solver s : {param::Solver::kBiCgStab, param::Solver::kDirect}) {
      ParamOptions options;
      options.weights = w;
      options.solver = s;
      options.tolerance = 1e-13;
      auto result = param::parameterize(grid.positions, grid.triangles, fixed, options);
      REQUIRE(result.is_ok());
      INFO(param::weights_name(w) << " / " << param::solver_name(s));
      CHECK(result.value().fallback_vertices == 0);
      CHECK(max_uv_error(grid, result.value().uv) < 1e-9);
    }
  }
}

TEST_CASE("shape-preserving and mean-value weights reproduce an irregular planar mesh") {
  const TriMesh mesh = irregular_planar_mesh(3);
  auto built = HalfedgeConnectivity::build(mesh.vertex_count(), mesh.triangles);
  REQUIRE(built.is_ok());
  uint32_t min_valence = 100, max_valence = 0;
  for (uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    if (built.value().is_boundary_vertex(v)) continue;
    min_valence = std::min(min_valence, built.value().valence(v));
    max_valence = std::max(max_valence, built.value().valence(v));
  }
  REQUIRE(min_valence <= 4);  // really irregular, not the grid's constant 6
  REQUIRE(max_valence >= 8);
  const FixedBoundary fixed = test::boundary_at_own_positions(mesh);
  for (Weights w : {Weights::kShapePreserving, Weights::kMeanValue}) {
    ParamOptions options;
    options.weights = w;
    options.tolerance = 1e-13;
    auto result = param::parameterize(mesh.positions, mesh.triangles, fixed, options);
    REQUIRE(result.is_ok());
    INFO(param::weights_name(w));
    CHECK(max_uv_error(mesh, result.value().uv) < 1e-9);
  }
  // Uniform weights have no linear precision: the same input visibly moves.
  ParamOptions uniform;
  uniform.weights = Weights::kUniform;
  auto moved = param::parameterize(mesh.positions, mesh.triangles, fixed, uniform);
  REQUIRE(moved.is_ok());
  CHECK(max_uv_error(mesh, moved.value().uv) > 1e-3);
}

TEST_CASE("boundary maps place the loop on a circle and on a polygon by chord length") {
  const TriMesh grid = test::planar_grid(8, 8);
  const std::vector<uint32_t> loop = test::single_boundary_loop(grid);
  REQUIRE(loop.size() == 32);
  const FixedBoundary circle = param::map_boundary_to_circle(grid.positions, loop);
  REQUIRE(circle.vertices == loop);
  for (size_t k = 0; k < loop.size(); ++k) {
    CHECK(std::hypot(circle.uv[k].x, circle.uv[k].y) == Approx(1.0).epsilon(1e-14));
    // Equal chords on the grid boundary: equal angles.
    const double angle = std::atan2(circle.uv[k].y, circle.uv[k].x);
    const double expected = 2.0 * M_PI * static_cast<double>(k) / 32.0;
    CHECK(std::remainder(angle - expected, 2.0 * M_PI) == Approx(0.0).margin(1e-12));
  }
  const std::vector<size_t> corners = param::corners_by_arclength(grid.positions, loop, 4);
  REQUIRE(corners == std::vector<size_t>{0, 8, 16, 24});
  const std::vector<Vec2> square = param::unit_square();
  const FixedBoundary mapped =
      param::map_boundary_to_polygon(grid.positions, loop, corners, square);
  REQUIRE(mapped.vertices.size() == loop.size());
  for (size_t i = 0; i < 4; ++i) {
    CHECK(mapped.uv[corners[i]].x == square[i].x);
    CHECK(mapped.uv[corners[i]].y == square[i].y);
  }
  // Between corners: on the side, evenly spaced (equal chords).
  CHECK(mapped.uv[4].x == Approx(0.5));
  CHECK(mapped.uv[4].y == Approx(0.0).margin(1e-15));
  // Corners out of cyclic order are rejected with an empty map (parameterize then refuses it).
  CHECK(param::map_boundary_to_polygon(grid.positions, loop, {0, 16, 8, 24}, square)
            .vertices.empty());
}

TEST_CASE("parameterize names what a non-disc patch is instead") {
  auto message_of = [](const TriMesh& mesh) {
    FixedBoundary none;
    auto result = param::parameterize(mesh.positions, mesh.triangles, none);
    REQUIRE_FALSE(result.is_ok());
    CHECK(result.status().code() == StatusCode::kInvalidMesh);
    return result.status().message();
  };
  CHECK_THAT(message_of(test::torus(12, 8)), Catch::Contains("closed surface (genus 1)"));
  CHECK_THAT(message_of(test::icosphere(1)), Catch::Contains("closed surface (genus 0)"));
  // A grid with its central face removed: an annulus.
  TriMesh annulus = test::planar_grid(6, 6);
  annulus.triangles.erase(annulus.triangles.begin() + 42);  // square (3, 3)
  CHECK_THAT(message_of(annulus), Catch::Contains("2 boundary loops"));
  // Two separate grids.
  TriMesh two = test::planar_grid(3, 3);
  const TriMesh other = test::planar_grid(3, 3);
  const auto offset = static_cast<uint32_t>(two.positions.size());
  for (const Vec3& p : other.positions) two.positions.push_back(p + Vec3{5.0, 0.0, 0.0});
  for (const Triangle& t : other.triangles) {
    two.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  CHECK_THAT(message_of(two), Catch::Contains("2 connected components"));
  // A vertex in no triangle.
  TriMesh isolated = test::planar_grid(3, 3);
  isolated.positions.push_back({9.0, 9.0, 0.0});
  CHECK_THAT(message_of(isolated), Catch::Contains("isolated"));
}

TEST_CASE("parameterize rejects an incomplete or malformed boundary") {
  const TriMesh grid = test::planar_grid(5, 5);
  FixedBoundary fixed = test::boundary_at_own_positions(grid);
  FixedBoundary incomplete = fixed;
  incomplete.vertices.pop_back();
  incomplete.uv.pop_back();
  auto r1 = param::parameterize(grid.positions, grid.triangles, incomplete);
  REQUIRE_FALSE(r1.is_ok());
  CHECK(r1.status().code() == StatusCode::kInvalidArgument);
  CHECK_THAT(r1.status().message(), Catch::Contains("boundary incomplete: 1 of 20"));
  FixedBoundary duplicated = fixed;
  duplicated.vertices.push_back(fixed.vertices[0]);
  duplicated.uv.push_back(fixed.uv[0]);
  auto r2 = param::parameterize(grid.positions, grid.triangles, duplicated);
  REQUIRE_FALSE(r2.is_ok());
  CHECK(r2.status().code() == StatusCode::kInvalidArgument);
  FixedBoundary mismatched = fixed;
  mismatched.uv.pop_back();
  CHECK(param::parameterize(grid.positions, grid.triangles, mismatched).status().code() ==
        StatusCode::kInvalidArgument);
  TriMesh nan_mesh = grid;
  nan_mesh.positions[7].y = std::nan("");
  CHECK(param::parameterize(nan_mesh.positions, nan_mesh.triangles, fixed).status().code() ==
        StatusCode::kInvalidArgument);
  ParamOptions cg;
  cg.weights = Weights::kShapePreserving;
  cg.solver = param::Solver::kConjugateGradient;
  auto r3 = param::parameterize(grid.positions, grid.triangles, fixed, cg);
  REQUIRE_FALSE(r3.is_ok());
  CHECK(r3.status().code() == StatusCode::kInvalidArgument);
}

TEST_CASE("an iterative solve that cannot converge is an error, not a result") {
  const TriMesh grid = test::planar_grid(40, 40, 0.3, 2);
  const FixedBoundary fixed =
      param::map_boundary_to_circle(grid.positions, test::single_boundary_loop(grid));
  ParamOptions options;
  options.preconditioner = param::Preconditioner::kDiagonal;
  options.max_iterations = 2;
  options.tolerance = 1e-14;
  auto result = param::parameterize(grid.positions, grid.triangles, fixed, options);
  REQUIRE_FALSE(result.is_ok());
  CHECK(result.status().code() == StatusCode::kLimitExceeded);
  CHECK_THAT(result.status().message(), Catch::Contains("did not converge"));
}

}  // namespace
}  // namespace semiwave
