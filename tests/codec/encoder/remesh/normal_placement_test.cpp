// Normal-mesh placement (RemeshOptions::placement = RemeshPlacement::kNormal): the remesh's
// contract, and a hidden benchmark over the dev meshes ("[.bench]": run it by its tag).
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "codec/common/semi_regular.h"
#include "codec/encoder/base_domain/component_domains.h"
#include "codec/encoder/mesh/mesh_repair.h"
#include "codec/encoder/metric/surface_distance.h"
#include "codec/encoder/remesh/chart_bvh.h"
#include "codec/encoder/remesh/remesh.h"
#include "tests/codec/encoder/remesh/remesh_fixture.h"
#include "tests/support/test_data.h"

namespace semiwave {
namespace {

using test::hierarchy_of;

Remesh remesh_with(const BaseDomain& domain, const SurfaceLocator& locator,
                   const SemiRegularHierarchy& h, int geometric, RemeshPlacement placement) {
  RemeshOptions options;
  options.geometric_levels = geometric;
  options.placement = placement;
  auto r = remesh(domain, locator, h, identity_face_map(domain.base.triangles.size()), options);
  INFO(r.status().to_string());
  REQUIRE(r.is_ok());
  return std::move(r).value();
}

// Adjacent triangle pairs of `mesh` folded by more than 90 degrees (normals' dot below zero).
size_t folds(const TriMesh& mesh) {
  std::vector<Vec3> normals;
  for (const Triangle& t : mesh.triangles) {
    normals.push_back(normalized(cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                                       mesh.positions[t[2]] - mesh.positions[t[0]])));
  }
  std::vector<std::pair<uint64_t, uint32_t>> edges;
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      uint64_t a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
      if (a > b) std::swap(a, b);
      edges.emplace_back((a << 32) | b, f);
    }
  }
  std::sort(edges.begin(), edges.end());
  size_t count = 0;
  for (size_t i = 0; i + 1 < edges.size(); ++i) {
    if (edges[i].first == edges[i + 1].first &&
        dot(normals[edges[i].second], normals[edges[i + 1].second]) < 0) {
      ++count;
    }
  }
  return count;
}

}  // namespace

TEST_CASE("normal placement: counts, determinism, on the surface, the prefix property",
          "[remesh][real][normal]") {
  const std::string name = GENERATE(as<std::string>{}, "cow.off", "camel.off");
  INFO(name);
  const test::DomainFixture& f = test::domain_fixture(name);
  for (int geometric : {0, 2}) {
    INFO("geometric levels " << geometric);
    const SemiRegularHierarchy coarse = hierarchy_of(f.domain, 3);
    const SemiRegularHierarchy fine = hierarchy_of(f.domain, 4);
    const Remesh a = remesh_with(f.domain, f.locator, coarse, geometric, RemeshPlacement::kNormal);
    const Remesh b = remesh_with(f.domain, f.locator, fine, geometric, RemeshPlacement::kNormal);
    const Remesh again =
        remesh_with(f.domain, f.locator, fine, geometric, RemeshPlacement::kNormal);
    REQUIRE(a.positions.size() == coarse.vertex_count(3));
    REQUIRE(b.positions.size() == fine.vertex_count(4));
    CHECK(b.normal_pierced > 0);
    // Every vertex inside a base face of levels geometric+1..4 is placed (base-edge vertices
    // keep the parametric placement).
    uint64_t inside_faces = fine.vertex_count(4) - fine.vertex_count(geometric);
    for (unsigned l = static_cast<unsigned>(geometric) + 1; l <= 4; ++l)
      inside_faces -= uint64_t{fine.base_edge_count()} << (l - 1);
    CHECK(b.normal_pierced + b.normal_missed + b.normal_flip_reverted == inside_faces);
    // Bit for bit: the same run twice, and level 3 of the J = 4 remesh is the J = 3 remesh.
    for (size_t i = 0; i < b.positions.size(); ++i) REQUIRE(b.positions[i] == again.positions[i]);
    for (size_t i = 0; i < a.positions.size(); ++i) REQUIRE(a.positions[i] == b.positions[i]);
    // Every vertex on the input surface.
    const double diagonal = bounding_box(f.input.positions).diagonal();
    CHECK(test::worst_distance_to_input(f, b.positions) <= 1e-9 * diagonal);
  }
}

TEST_CASE("normal placement folds no more triangles than parametric placement (smooth meshes)",
          "[remesh][real][normal]") {
  for (const char* name : {"bunny00.off", "knot1.off"}) {
    INFO(name);
    const test::DomainFixture& f = test::domain_fixture(name);
    const SemiRegularHierarchy h = hierarchy_of(f.domain, 4);
    for (int geometric : {0, 3}) {
      INFO("geometric levels " << geometric);
      const size_t parametric = folds(remesh_level(
          remesh_with(f.domain, f.locator, h, geometric, RemeshPlacement::kParametric), h, 4));
      const size_t normal = folds(remesh_level(
          remesh_with(f.domain, f.locator, h, geometric, RemeshPlacement::kNormal), h, 4));
      WARN(name << " G=" << geometric << ": folds parametric " << parametric << ", normal "
                << normal);
      CHECK(normal <= parametric);
    }
  }
}

TEST_CASE("stretch-reduced region maps: determinism, on the surface, the prefix property, no folds",
          "[remesh][real][stretch]") {
  for (const char* name : {"cow.off", "bunny00.off"}) {
    INFO(name);
    const test::DomainFixture& f = test::domain_fixture(name);
    RemeshOptions options;
    options.geometric_levels = 2;
    options.stretch_iterations = 5;
    const BaseFaceMap map = identity_face_map(f.domain.base.triangles.size());
    const SemiRegularHierarchy coarse = hierarchy_of(f.domain, 3);
    const SemiRegularHierarchy fine = hierarchy_of(f.domain, 4);
    auto a = remesh(f.domain, f.locator, coarse, map, options);
    auto b = remesh(f.domain, f.locator, fine, map, options);
    auto again = remesh(f.domain, f.locator, fine, map, options);
    REQUIRE(a.is_ok());
    REQUIRE(b.is_ok());
    REQUIRE(again.is_ok());
    REQUIRE(b.value().positions.size() == fine.vertex_count(4));
    CHECK(b.value().positions == again.value().positions);
    for (size_t i = 0; i < a.value().positions.size(); ++i) {
      REQUIRE(a.value().positions[i] == b.value().positions[i]);
    }
    const double diagonal = bounding_box(f.input.positions).diagonal();
    CHECK(test::worst_distance_to_input(f, b.value().positions) <= 1e-9 * diagonal);
    if (std::string(name) == "bunny00.off") {
      const size_t plain = folds(remesh_level(
          remesh_with(f.domain, f.locator, fine, 2, RemeshPlacement::kParametric), fine, 4));
      CHECK(folds(remesh_level(b.value(), fine, 4)) <= plain);
    }
  }
  RemeshOptions bad;
  bad.stretch_iterations = -1;
  const test::DomainFixture& f = test::domain_fixture("cow.off");
  CHECK(remesh(f.domain, f.locator, hierarchy_of(f.domain, 1),
               identity_face_map(f.domain.base.triangles.size()), bad)
            .status()
            .code() == StatusCode::kInvalidArgument);
}

TEST_CASE("normal placement: invalid reach is refused", "[remesh][real][normal]") {
  const test::DomainFixture& f = test::domain_fixture("cow.off");
  const SemiRegularHierarchy h = hierarchy_of(f.domain, 1);
  RemeshOptions options;
  options.placement = RemeshPlacement::kNormal;
  options.normal_reach = 0;
  CHECK(remesh(f.domain, f.locator, h, identity_face_map(f.domain.base.triangles.size()), options)
            .status()
            .code() == StatusCode::kInvalidArgument);
}

// What `semiwave remesh MESH OUT --levels 5 --geometric G --json` measures (the same reading,
// repair, base domain and 100k distance samples), for parametric and normal placement.
struct Variant {
  const char* name;
  int geometric;
  RemeshPlacement placement;
  double reach;
  int stretch_iterations = 0;
};

void bench(const std::vector<const char*>& meshes, const std::vector<Variant>& variants) {
  const int levels = 5;
  std::printf("%-22s %-22s %8s %9s %8s %8s %8s %8s\n", "mesh", "variant", "PSNR", "Haus%",
              "seconds", "pierced", "missed", "flipped");
  for (const char* name : meshes) {
    auto input = read_mesh_for_codec(test::real_mesh(name));
    REQUIRE(input.is_ok());
    auto domain = build_base_domain_for_any_mesh(input.value());
    REQUIRE(domain.is_ok());
    const SurfaceLocator locator(domain.value());
    const SemiRegularHierarchy h = hierarchy_of(domain.value(), levels);
    DistanceOptions distance_options;
    distance_options.samples = 100000;
    const SurfaceDistanceReference reference(input.value(), distance_options);
    for (const Variant& v : variants) {
      RemeshOptions options;
      options.geometric_levels = v.geometric;
      options.placement = v.placement;
      options.normal_reach = v.reach;
      options.stretch_iterations = v.stretch_iterations;
      const auto start = std::chrono::steady_clock::now();
      auto r = remesh(domain.value(), locator, h,
                      identity_face_map(domain.value().base.triangles.size()), options);
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      REQUIRE(r.is_ok());
      const SurfaceDistance d = reference.measure(remesh_level(r.value(), h, levels));
      std::printf("%-22s %-22s %8.2f %9.4f %8.2f %8zu %8zu %8zu\n", name, v.name, d.psnr,
                  100 * d.hausdorff, seconds, r.value().normal_pierced, r.value().normal_missed,
                  r.value().normal_flip_reverted);
      std::fflush(stdout);
    }
  }
}

TEST_CASE("bench: normal placement on the dev meshes at J = 5", "[.bench]") {
  bench({"bunny00.off", "fandisk.off", "elephant.off", "knot1.off", "mushroom.off",
         "ChineseDragon-10kv.off", "bones.off", "camel.off", "cow.off"},
        {{"G=3 parametric", 3, RemeshPlacement::kParametric, 1},
         {"G=5 parametric", 5, RemeshPlacement::kParametric, 1},
         {"G=3 normal", 3, RemeshPlacement::kNormal, 1},
         {"G=0 normal", 0, RemeshPlacement::kNormal, 1}});
}

TEST_CASE("bench: stretch-reduced region maps", "[.bench-stretch]") {
  bench({"cow.off", "camel.off", "elephant.off", "bones.off", "bunny00.off", "fandisk.off",
         "knot1.off", "mushroom.off", "ChineseDragon-10kv.off"},
        {{"G=3 stretch 5", 3, RemeshPlacement::kParametric, 1, 5},
         {"G=3 stretch 20", 3, RemeshPlacement::kParametric, 1, 20},
         {"G=5 stretch 20", 5, RemeshPlacement::kParametric, 1, 20},
         {"G=3 stretch 20 normal", 3, RemeshPlacement::kNormal, 1, 20}});
}

TEST_CASE("bench: stretch iterations", "[.bench-stretch-iterations]") {
  bench({"cow.off", "camel.off", "elephant.off", "bones.off"},
        {{"G=3 stretch 5", 3, RemeshPlacement::kParametric, 1, 5},
         {"G=3 stretch 20", 3, RemeshPlacement::kParametric, 1, 20},
         {"G=4 stretch 20", 4, RemeshPlacement::kParametric, 1, 20}});
}

TEST_CASE("bench: normal placement reach on the meshes with protrusions", "[.bench-reach]") {
  bench({"camel.off", "cow.off", "elephant.off", "bones.off"},
        {{"G=3 normal reach 1", 3, RemeshPlacement::kNormal, 1},
         {"G=3 normal reach 2", 3, RemeshPlacement::kNormal, 2},
         {"G=3 normal reach 4", 3, RemeshPlacement::kNormal, 4},
         {"G=3 normal reach 16", 3, RemeshPlacement::kNormal, 16},
         {"G=1 normal reach 4", 1, RemeshPlacement::kNormal, 4}});
}

}  // namespace semiwave

namespace semiwave {
TEST_CASE("diag: where the remesh misses the input", "[.diag]") {
  for (const char* name : {"cow.off", "bones.off", "elephant.off"}) {
    auto input = read_mesh_for_codec(test::real_mesh(name));
    REQUIRE(input.is_ok());
    auto domain = build_base_domain_for_any_mesh(input.value());
    REQUIRE(domain.is_ok());
    const BaseDomain& d = domain.value();
    const SurfaceLocator locator(d);
    const SemiRegularHierarchy h = hierarchy_of(d, 5);
    RemeshOptions options;
    options.geometric_levels = 3;
    options.stretch_iterations = 20;
    auto rr = remesh(d, locator, h, identity_face_map(d.base.triangles.size()), options);
    REQUIRE(rr.is_ok());
    const Remesh& r = rr.value();
    const TriMesh level = remesh_level(r, h, 5);
    DistanceOptions o;
    o.samples = 100000;
    const SurfaceDistance sd = surface_distance(input.value(), level, o);
    std::printf("%s: max_ab %.4f%% max_ba %.4f%% rms_ab %.2e rms_ba %.2e\n", name, 100 * sd.max_ab,
                100 * sd.max_ba, sd.rms_ab, sd.rms_ba);
    Chart c;
    c.xyz = level.positions;
    c.uv.assign(c.xyz.size(), Vec2{});
    c.triangles = level.triangles;
    const ChartBvh bvh(c);
    const double diag = bounding_box(input.value().positions).diagonal();
    std::vector<std::pair<double, uint32_t>> worst;
    for (uint32_t v = 0; v < input.value().positions.size(); ++v) {
      double d2 = 0;
      bvh.closest(input.value().positions[v], &d2);
      worst.emplace_back(std::sqrt(d2) / diag, v);
    }
    std::sort(worst.rbegin(), worst.rend());
    size_t over = 0;
    for (auto& w : worst) over += w.first > 0.0025;
    std::printf("  input vertices farther than 0.25%%: %zu of %zu\n", over, worst.size());
    for (size_t i = 0; i < std::min<size_t>(8, worst.size()); ++i) {
      const uint32_t v = worst[i].second;
      const DomainPoint p = d.vertex_map[v];
      const Vec3 x = input.value().positions[v];
      std::printf("  v%u %.4f%% at (%.3f %.3f %.3f) base face %u uv (%.4f %.4f)\n", v,
                  100 * worst[i].first, x.x, x.y, x.z, p.face, p.u, p.v);
    }
  }
}
}  // namespace semiwave
