// Bijectivity, weight properties and solver agreement on real meshes and on geodesic discs cut
// from them (about 100 to 20,000 vertices).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <string>

#include "codec/common/halfedge.h"
#include "codec/encoder/param/boundary_map.h"
#include "codec/encoder/param/disc_topology.h"
#include "codec/encoder/param/distortion.h"
#include "codec/encoder/param/geodesic_disc.h"
#include "codec/encoder/param/parameterize.h"
#include "codec/encoder/param/weights.h"
#include "tests/codec/encoder/param/param_test_support.h"
#include "tests/support/procedural_meshes.h"
#include "tests/support/test_data.h"

namespace semiwave {
namespace {

using param::Weights;

struct NamedPatch {
  std::string name;
  TriMesh mesh;
};

const TriMesh& real(const std::string& name) {
  static std::map<std::string, TriMesh> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, test::read_off(test::real_mesh(name))).first;
  return it->second;
}

TriMesh disc_from(const std::string& name, uint32_t center, size_t vertices) {
  const TriMesh& mesh = real(name);
  auto adjacency = HalfedgeConnectivity::build(mesh.vertex_count(), mesh.triangles);
  REQUIRE(adjacency.is_ok());
  auto disc = param::cut_geodesic_disc(mesh, adjacency.value(), center, vertices);
  REQUIRE(disc.is_ok());
  return disc.value().patch;
}

// mushroom.off itself and discs of ~100 to ~20,000 vertices from bunny00, fandisk and camel.
const std::vector<NamedPatch>& patches() {
  static const std::vector<NamedPatch> all = [] {
    std::vector<NamedPatch> p;
    p.push_back({"mushroom", real("mushroom.off")});
    for (size_t n : {100, 2000, 20000})
      p.push_back({"bunny00/" + std::to_string(n), disc_from("bunny00.off", 1000, n)});
    for (size_t n : {150, 4000})
      p.push_back({"fandisk/" + std::to_string(n), disc_from("fandisk.off", 300, n)});
    for (size_t n : {500, 8000})
      p.push_back({"camel/" + std::to_string(n), disc_from("camel.off", 4000, n)});
    return p;
  }();
  return all;
}

param::FixedBoundary boundary(const TriMesh& mesh, const std::string& shape) {
  const std::vector<uint32_t> loop = test::single_boundary_loop(mesh);
  if (shape == "circle") return param::map_boundary_to_circle(mesh.positions, loop);
  const size_t corners = shape == "triangle" ? 3 : 4;
  return param::map_boundary_to_polygon(
      mesh.positions, loop, param::corners_by_arclength(mesh.positions, loop, corners),
      corners == 3 ? param::regular_polygon(3) : param::unit_square());
}

TEST_CASE("geodesic discs are discs of the requested size") {
  for (const NamedPatch& p : patches()) {
    auto adjacency = HalfedgeConnectivity::build(p.mesh.vertex_count(), p.mesh.triangles);
    REQUIRE(adjacency.is_ok());
    INFO(p.name << ": " << param::describe_topology(param::patch_topology(adjacency.value())));
    CHECK(param::check_disc(adjacency.value()).is_ok());
  }
  CHECK(disc_from("bunny00.off", 1000, 20000).vertex_count() > 19000);
  CHECK(disc_from("fandisk.off", 300, 150).vertex_count() > 100);
  // A closed mesh cannot be taken whole: growth stops before closing it, still a disc.
  const TriMesh& knot = real("knot1.off");
  auto adjacency = HalfedgeConnectivity::build(knot.vertex_count(), knot.triangles);
  REQUIRE(adjacency.is_ok());
  auto whole = param::cut_geodesic_disc(knot, adjacency.value(), 0, knot.vertex_count() + 10);
  REQUIRE(whole.is_ok());
  const TriMesh& patch = whole.value().patch;
  auto patch_adjacency = HalfedgeConnectivity::build(patch.vertex_count(), patch.triangles);
  REQUIRE(patch_adjacency.is_ok());
  CHECK(param::check_disc(patch_adjacency.value()).is_ok());
  CHECK(patch.vertex_count() > knot.vertex_count() * 9 / 10);
  CHECK(param::cut_geodesic_disc(knot, adjacency.value(), 1u << 30, 100).status().code() ==
        StatusCode::kInvalidArgument);
  // A torus asked for more than it has: growth must stop short of closing either handle loop.
  const TriMesh torus = test::torus(40, 16);
  auto torus_adjacency = HalfedgeConnectivity::build(torus.vertex_count(), torus.triangles);
  REQUIRE(torus_adjacency.is_ok());
  auto torus_disc = param::cut_geodesic_disc(torus, torus_adjacency.value(), 5, 100000);
  REQUIRE(torus_disc.is_ok());
  const TriMesh& t = torus_disc.value().patch;
  auto t_adjacency = HalfedgeConnectivity::build(t.vertex_count(), t.triangles);
  REQUIRE(t_adjacency.is_ok());
  INFO(param::describe_topology(param::patch_topology(t_adjacency.value())));
  CHECK(param::check_disc(t_adjacency.value()).is_ok());
  CHECK(t.vertex_count() > torus.vertex_count() / 2);
}

TEST_CASE("convex weights are positive and sum to one at every interior vertex of real patches") {
  for (const NamedPatch& p : patches()) {
    auto adjacency = HalfedgeConnectivity::build(p.mesh.vertex_count(), p.mesh.triangles);
    REQUIRE(adjacency.is_ok());
    for (Weights method : {Weights::kShapePreserving, Weights::kMeanValue, Weights::kUniform}) {
      size_t failed = 0, bad = 0;
      std::vector<Vec3> ring;
      std::vector<double> w;
      for (uint32_t v = 0; v < p.mesh.vertex_count(); ++v) {
        if (adjacency.value().is_boundary_vertex(v)) continue;
        ring.clear();
        for (uint32_t j : adjacency.value().one_ring(v)) ring.push_back(p.mesh.positions[j]);
        if (!param::convex_weights(method, p.mesh.positions[v], ring, &w)) ++failed;
        double sum = 0.0;
        bool positive = true;
        for (double x : w) {
          positive = positive && x > 0.0 && std::isfinite(x);
          sum += x;
        }
        if (!positive || std::abs(sum - 1.0) > 1e-12) ++bad;
      }
      INFO(p.name << " " << param::weights_name(method));
      CHECK(failed == 0);  // the method itself, without the fallback chain
      CHECK(bad == 0);
    }
  }
}

TEST_CASE("convex weights give bijective maps on real patches; harmonic flips are reported") {
  for (const NamedPatch& p : patches()) {
    for (const std::string shape : {"circle", "triangle", "square"}) {
      const param::FixedBoundary fixed = boundary(p.mesh, shape);
      for (Weights method : {Weights::kShapePreserving, Weights::kMeanValue, Weights::kUniform,
                             Weights::kHarmonic}) {
        param::ParamOptions options;
        options.weights = method;
        auto result = param::parameterize(p.mesh.positions, p.mesh.triangles, fixed, options);
        INFO(p.name << " " << shape << " " << param::weights_name(method));
        REQUIRE(result.is_ok());
        const param::Distortion d =
            param::measure_distortion(p.mesh.positions, p.mesh.triangles, result.value().uv);
        if (method == Weights::kHarmonic) {
          if (d.flipped > 0) {
            WARN("harmonic map of " << p.name << " onto a " << shape << ": " << d.flipped
                                    << " flipped triangles of " << p.mesh.face_count());
          }
        } else {
          CHECK(d.flipped == 0);
          CHECK(result.value().fallback_vertices == 0);
        }
        CHECK(result.value().residual < 1e-9);
        CHECK(d.stretch_l2 >= 1.0);
      }
    }
  }
}

double relative_difference(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double diff = 0.0, size = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    diff += (a[i].x - b[i].x) * (a[i].x - b[i].x) + (a[i].y - b[i].y) * (a[i].y - b[i].y);
    size += b[i].x * b[i].x + b[i].y * b[i].y;
  }
  return std::sqrt(diff / size);
}

TEST_CASE("Bi-CGSTAB, CG and the direct solvers give the same map") {
  for (const NamedPatch& p : patches()) {
    if (p.mesh.vertex_count() > 5000) continue;  // the direct reference is the slow part
    const param::FixedBoundary fixed = boundary(p.mesh, "circle");
    for (Weights method :
         {Weights::kShapePreserving, Weights::kMeanValue, Weights::kUniform, Weights::kHarmonic}) {
      param::ParamOptions options;
      options.weights = method;
      options.tolerance = 1e-12;
      options.solver = param::Solver::kDirect;
      auto direct = param::parameterize(p.mesh.positions, p.mesh.triangles, fixed, options);
      REQUIRE(direct.is_ok());
      std::vector<param::Solver> iterative = {param::Solver::kBiCgStab};
      if (method == Weights::kHarmonic || method == Weights::kUniform) {
        iterative.push_back(param::Solver::kConjugateGradient);
      }
      for (param::Solver s : iterative) {
        for (param::Preconditioner pre :
             {param::Preconditioner::kIncomplete, param::Preconditioner::kDiagonal}) {
          options.solver = s;
          options.preconditioner = pre;
          auto solved = param::parameterize(p.mesh.positions, p.mesh.triangles, fixed, options);
          INFO(p.name << " " << param::weights_name(method) << " " << param::solver_name(s));
          REQUIRE(solved.is_ok());
          CHECK(solved.value().iterations > 0);
          CHECK(relative_difference(solved.value().uv, direct.value().uv) < 1e-8);
        }
      }
    }
  }
}

TEST_CASE("a warm start from the converged map needs (almost) no iterations") {
  const TriMesh& mesh = patches()[2].mesh;  // bunny00 disc of 2000
  const param::FixedBoundary fixed = boundary(mesh, "circle");
  auto cold = param::parameterize(mesh.positions, mesh.triangles, fixed);
  REQUIRE(cold.is_ok());
  param::ParamOptions options;
  options.warm_start = &cold.value().uv;
  auto warm = param::parameterize(mesh.positions, mesh.triangles, fixed, options);
  REQUIRE(warm.is_ok());
  CHECK(warm.value().iterations < cold.value().iterations);
  CHECK(relative_difference(warm.value().uv, cold.value().uv) < 1e-9);
}

TEST_CASE("the shape-preserving map of mushroom, as a planar mesh, is reproduced exactly") {
  // A real irregular planar triangulation: mushroom's own flip-free parameterization.
  const TriMesh& mushroom = real("mushroom.off");
  auto map =
      param::parameterize(mushroom.positions, mushroom.triangles, boundary(mushroom, "circle"));
  REQUIRE(map.is_ok());
  TriMesh planar = mushroom;
  for (size_t v = 0; v < planar.vertex_count(); ++v)
    planar.positions[v] = {map.value().uv[v].x, map.value().uv[v].y, 0.0};
  const param::FixedBoundary own = test::boundary_at_own_positions(planar);
  for (Weights method : {Weights::kShapePreserving, Weights::kMeanValue}) {
    param::ParamOptions options;
    options.weights = method;
    options.tolerance = 1e-14;
    options.solver = param::Solver::kDirect;
    auto again = param::parameterize(planar.positions, planar.triangles, own, options);
    REQUIRE(again.is_ok());
    double worst = 0.0;
    for (size_t v = 0; v < planar.vertex_count(); ++v) {
      worst = std::max(worst, std::hypot(again.value().uv[v].x - planar.positions[v].x,
                                         again.value().uv[v].y - planar.positions[v].y));
    }
    INFO(param::weights_name(method));
    CHECK(worst < 1e-9);
  }
}

}  // namespace
}  // namespace semiwave
