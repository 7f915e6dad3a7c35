// The weight formulas on hand-made fans: exact cases, a centre on a segment, degenerate input.
#include "codec/encoder/param/weights.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "codec/encoder/param/distortion.h"
#include "codec/encoder/param/parameterize.h"
#include "tests/codec/encoder/param/param_test_support.h"
#include "tests/support/procedural_meshes.h"

namespace semiwave {
namespace {

using param::Weights;

std::vector<Vec3> regular_fan(int d, double radius = 1.0) {
  std::vector<Vec3> ring;
  for (int k = 0; k < d; ++k) {
    const double a = 2.0 * M_PI * k / d;
    ring.push_back({radius * std::cos(a), radius * std::sin(a), 0.0});
  }
  return ring;
}

void check_convex(const std::vector<double>& w, size_t d) {
  REQUIRE(w.size() == d);
  double sum = 0.0;
  for (double x : w) {
    CHECK(std::isfinite(x));
    CHECK(x > 0.0);
    sum += x;
  }
  CHECK(sum == Approx(1.0).epsilon(1e-14));
}

TEST_CASE("regular fans get uniform weights; the centre on a segment (even valence) is handled") {
  for (int d : {3, 4, 5, 6, 8, 11}) {
    std::vector<double> w;
    // Even d: the centre lies on the segment between opposite neighbours, two candidate
    // triangles per neighbour -- the robust case of Floater's construction.
    REQUIRE(param::shape_preserving_weights({0, 0, 0}, regular_fan(d), &w));
    check_convex(w, d);
    for (double x : w) CHECK(x == Approx(1.0 / d).epsilon(1e-12));
    REQUIRE(param::mean_value_weights({0, 0, 0}, regular_fan(d), &w));
    for (double x : w) CHECK(x == Approx(1.0 / d).epsilon(1e-12));
  }
}

TEST_CASE("shape-preserving weights reproduce the centre of a planar fan (linear precision)") {
  const std::vector<Vec3> ring = {{1.0, 0.1, 0},   {0.7, 0.9, 0},  {-0.2, 1.3, 0}, {-1.1, 0.2, 0},
                                  {-0.4, -0.8, 0}, {0.6, -1.2, 0}, {1.5, -0.5, 0}};
  const Vec3 center{0.05, -0.02, 0.0};
  for (Weights method : {Weights::kShapePreserving, Weights::kMeanValue}) {
    std::vector<double> w;
    REQUIRE(param::convex_weights(method, center, ring, &w));
    check_convex(w, ring.size());
    Vec3 combination;
    for (size_t k = 0; k < ring.size(); ++k) combination += w[k] * ring[k];
    CHECK(combination.x == Approx(center.x).margin(1e-14));
    CHECK(combination.y == Approx(center.y).margin(1e-14));
  }
}

TEST_CASE("degenerate fans fall back to valid convex weights, never NaN") {
  std::vector<double> w;
  // A neighbour at the centre's position: zero-length edge.
  std::vector<Vec3> collapsed = regular_fan(6);
  collapsed[2] = {0.0, 0.0, 0.0};
  CHECK_FALSE(param::shape_preserving_weights({0, 0, 0}, collapsed, &w));
  CHECK_FALSE(param::mean_value_weights({0, 0, 0}, collapsed, &w));
  CHECK_FALSE(param::convex_weights(Weights::kShapePreserving, {0, 0, 0}, collapsed, &w));
  check_convex(w, 6);  // uniform, the end of the chain
  // Two coincident neighbours: a zero angle.
  std::vector<Vec3> zero_angle = regular_fan(6);
  zero_angle[3] = zero_angle[4];
  param::convex_weights(Weights::kShapePreserving, {0, 0, 0}, zero_angle, &w);
  check_convex(w, 6);
  param::convex_weights(Weights::kMeanValue, {0, 0, 0}, zero_angle, &w);
  check_convex(w, 6);
  // All neighbours in one direction: total angle zero.
  const std::vector<Vec3> needle = {{1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  param::convex_weights(Weights::kShapePreserving, {0, 0, 0}, needle, &w);
  check_convex(w, 3);
  // Cotangent weights stay finite on all of them.
  for (const auto& ring : {collapsed, zero_angle, needle}) {
    REQUIRE(param::cotangent_weights({0, 0, 0}, ring, &w));
    for (double x : w) CHECK(std::isfinite(x));
  }
}

TEST_CASE("a patch with a collapsed edge still parameterizes without NaN or flips elsewhere") {
  TriMesh grid = test::planar_grid(10, 10, 0.2, 5);
  grid.positions[45] = grid.positions[46];  // two interior vertices at one point
  const param::FixedBoundary fixed = test::boundary_at_own_positions(grid);
  for (Weights method :
       {Weights::kShapePreserving, Weights::kMeanValue, Weights::kHarmonic, Weights::kUniform}) {
    param::ParamOptions options;
    options.weights = method;
    auto result = param::parameterize(grid.positions, grid.triangles, fixed, options);
    INFO(param::weights_name(method));
    REQUIRE(result.is_ok());
    for (const Vec2& p : result.value().uv) CHECK((std::isfinite(p.x) && std::isfinite(p.y)));
    if (method == Weights::kShapePreserving || method == Weights::kMeanValue) {
      CHECK(result.value().fallback_vertices == 2);
      CHECK(param::measure_distortion(grid.positions, grid.triangles, result.value().uv).flipped ==
            0);
    }
  }
}

TEST_CASE("distortion: an isometry measures 1 and 0, scaling does not matter, flips are counted") {
  const TriMesh grid = test::planar_grid(6, 5, 0.3, 9);
  std::vector<Vec2> uv;
  for (const Vec3& p : grid.positions) uv.push_back({p.x, p.y});
  param::Distortion d = param::measure_distortion(grid.positions, grid.triangles, uv);
  CHECK(d.flipped == 0);
  CHECK(d.angle_max < 1e-12);
  CHECK(d.stretch_l2 == Approx(1.0).epsilon(1e-12));
  // Rotated, scaled and moved: still an isometry up to scale.
  for (Vec2& p : uv) p = {3.0 * (0.6 * p.x - 0.8 * p.y) + 2.0, 3.0 * (0.8 * p.x + 0.6 * p.y) - 1.0};
  d = param::measure_distortion(grid.positions, grid.triangles, uv);
  CHECK(d.angle_max < 1e-12);
  CHECK(d.stretch_l2 == Approx(1.0).epsilon(1e-12));
  // An anisotropic scale: stretch sqrt((a^2 + b^2) / 2) / sqrt(a b) for 1/a, 1/b singular values.
  for (size_t v = 0; v < uv.size(); ++v) uv[v] = {2.0 * grid.positions[v].x, grid.positions[v].y};
  d = param::measure_distortion(grid.positions, grid.triangles, uv);
  CHECK(d.stretch_l2 == Approx(std::sqrt((0.25 + 1.0) / 2.0) * std::sqrt(2.0)).epsilon(1e-12));
  CHECK(d.angle_mean > 0.05);
  // Mirror: every triangle flips.
  for (Vec2& p : uv) p.x = -p.x;
  d = param::measure_distortion(grid.positions, grid.triangles, uv);
  CHECK(d.flipped == grid.face_count());
}

}  // namespace
}  // namespace semiwave
