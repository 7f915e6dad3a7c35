#include "codec/encoder/remesh/remesh.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "codec/common/semi_regular.h"
#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/metric/surface_distance.h"
#include "codec/encoder/remesh/remesh_quality.h"
#include "codec/encoder/tiling/surface_topology.h"
#include "tests/codec/encoder/remesh/remesh_fixture.h"
#include "tests/support/test_data.h"

namespace semiwave {
namespace {

using test::hierarchy_of;

Remesh remesh_of(const test::DomainFixture& f, const SemiRegularHierarchy& h, int geometric) {
  RemeshOptions options;
  options.geometric_levels = geometric;
  auto r =
      remesh(f.domain, f.locator, h, identity_face_map(f.domain.base.triangles.size()), options);
  INFO(r.status().to_string());
  REQUIRE(r.is_ok());
  return std::move(r).value();
}

uint64_t expected_vertices(uint64_t v0, uint64_t e0, uint64_t f0, int j) {
  const uint64_t p = uint64_t{1} << j;
  return v0 + e0 * (p - 1) + f0 * (p - 1) * (p - 2) / 2;
}

}  // namespace

TEST_CASE("remesh of every dev mesh: exact counts, the input's topology, distance falls with j",
          "[remesh][real]") {
  const std::string name =
      GENERATE(as<std::string>{}, "bunny00.off", "fandisk.off", "elephant.off", "knot1.off",
               "mushroom.off", "ChineseDragon-10kv.off", "bones.off", "camel.off", "cow.off");
  INFO(name);
  const test::DomainFixture& f = test::domain_fixture(name);
  const int levels = 3;
  const SemiRegularHierarchy h = hierarchy_of(f.domain, levels);
  const Remesh r = remesh_of(f, h, /*geometric=*/2);
  REQUIRE(r.positions.size() == h.vertex_count(levels));

  auto input_topology = surface_topology(f.input.positions.size(), f.input.triangles);
  REQUIRE(input_topology.is_ok());
  auto base_topology = surface_topology(f.domain.base.positions.size(), f.domain.base.triangles);
  REQUIRE(base_topology.is_ok());
  const uint64_t v0 = f.domain.base.positions.size();
  const uint64_t f0 = f.domain.base.triangles.size();
  const auto e0 = static_cast<uint64_t>(static_cast<int64_t>(v0) + static_cast<int64_t>(f0) -
                                        base_topology.value().euler);

  DistanceOptions distance_options;
  distance_options.samples = 20000;
  const SurfaceDistanceReference reference(f.input, distance_options);
  double previous_rms = HUGE_VAL;
  for (int j = 0; j <= levels; ++j) {
    INFO("level " << j);
    const TriMesh level = remesh_level(r, h, j);
    CHECK(level.triangles.size() == f0 * (uint64_t{1} << (2 * j)));
    CHECK(level.positions.size() == expected_vertices(v0, e0, f0, j));
    for (const Vec3& p : level.positions) REQUIRE(is_finite(p));
    auto topology = surface_topology(level.positions.size(), level.triangles);
    REQUIRE(topology.is_ok());
    CHECK(topology.value().genus == input_topology.value().genus);
    CHECK(topology.value().boundary_loops == input_topology.value().boundary_loops);
    CHECK(topology.value().components == input_topology.value().components);
    const double rms = reference.measure(level).rms;
    CHECK(rms < previous_rms);
    previous_rms = rms;
  }
}

TEST_CASE("level j-1 of a remesh is exactly the first V_{j-1} vertices of level j",
          "[remesh][real]") {
  const test::DomainFixture& f = test::domain_fixture("cow.off");
  for (int geometric : {0, 2}) {
    const SemiRegularHierarchy coarse = hierarchy_of(f.domain, 2);
    const SemiRegularHierarchy fine = hierarchy_of(f.domain, 3);
    const Remesh a = remesh_of(f, coarse, geometric);
    const Remesh b = remesh_of(f, fine, geometric);
    REQUIRE(a.positions.size() == coarse.vertex_count(2));
    for (size_t i = 0; i < a.positions.size(); ++i) REQUIRE(a.positions[i] == b.positions[i]);
    for (int j = 0; j <= 2; ++j) CHECK(coarse.triangles(j) == fine.triangles(j));
  }
}

TEST_CASE("the connectivity the decoder builds from the base mesh alone equals the encoder's",
          "[remesh][real]") {
  const test::DomainFixture& f = test::domain_fixture("fandisk.off");
  // The decoder only has the base mesh: write it, read it back, rebuild the hierarchy.
  const std::string path = test::temp_dir() + "/base.off";
  REQUIRE(write_mesh(path, f.domain.base).is_ok());
  auto reread = read_mesh(path);
  REQUIRE(reread.is_ok());
  const SemiRegularHierarchy encoder = hierarchy_of(f.domain, 4);
  auto decoder = SemiRegularHierarchy::build(static_cast<uint32_t>(reread.value().positions.size()),
                                             reread.value().triangles, 4);
  REQUIRE(decoder.is_ok());
  for (int j = 0; j <= 4; ++j) {
    CHECK(decoder.value().triangles(j) == encoder.triangles(j));
    CHECK(decoder.value().vertex_count(j) == encoder.vertex_count(j));
    if (j > 0) CHECK(decoder.value().parents(j) == encoder.parents(j));
  }
}

TEST_CASE("a reordered, rotated, perturbed base (as Draco returns it) samples the same surface",
          "[remesh][real]") {
  const test::DomainFixture& f = test::domain_fixture("cow.off");
  const TriMesh& base = f.domain.base;
  // Reverse the vertex order, rotate every face's corners, reverse the face order, and move
  // every position by a quantization-sized offset.
  const auto n = static_cast<uint32_t>(base.positions.size());
  TriMesh decoded;
  decoded.positions.resize(n);
  for (uint32_t i = 0; i < n; ++i) {
    decoded.positions[n - 1 - i] = base.positions[i] + Vec3{1e-6, -1e-6, 1e-6};
  }
  for (size_t k = base.triangles.size(); k-- > 0;) {
    const Triangle& t = base.triangles[k];
    decoded.triangles.push_back({n - 1 - t[1], n - 1 - t[2], n - 1 - t[0]});
  }
  const double diagonal = bounding_box(base.positions).diagonal();
  auto map = match_base_meshes(base, decoded, 1e-3 * diagonal);
  INFO(map.status().to_string());
  REQUIRE(map.is_ok());
  auto h = SemiRegularHierarchy::build(n, decoded.triangles, 3);
  REQUIRE(h.is_ok());
  auto r = remesh(f.domain, f.locator, h.value(), map.value(), RemeshOptions{});
  REQUIRE(r.is_ok());
  // Every sample lies on the input surface: compare with the identity-mapped remesh, whose
  // vertices are the same set of surface points in another order.
  const SemiRegularHierarchy identity_h = hierarchy_of(f.domain, 3);
  const Remesh identity = remesh_of(f, identity_h, 0);
  DistanceOptions options;
  options.samples = 20000;
  const double d = surface_distance(remesh_level(identity, identity_h, 3),
                                    remesh_level(r.value(), h.value(), 3), options)
                       .hausdorff;
  CHECK(d < 1e-9);
  SECTION("a base that is not the same mesh is refused") {
    decoded.positions[0] = decoded.positions[0] + Vec3{diagonal, 0, 0};
    CHECK_FALSE(match_base_meshes(base, decoded, 1e-3 * diagonal).is_ok());
  }
}

TEST_CASE("bunny00 at J = 5: within 0.01% of the diagonal in RMS (PSNR >= 80 dB)",
          "[remesh][real]") {
  const test::DomainFixture& f = test::domain_fixture("bunny00.off");
  const SemiRegularHierarchy h = hierarchy_of(f.domain, 5);
  const Remesh r = remesh_of(f, h, 3);
  DistanceOptions options;
  options.samples = 100000;
  const SurfaceDistance d = surface_distance(f.input, remesh_level(r, h, 5), options);
  WARN("bunny00 J=5 (3 geometric + 2 parametric): PSNR " << d.psnr << " dB, RMS " << d.rms
                                                         << ", Hausdorff " << d.hausdorff);
  CHECK(d.psnr >= 80.0);
}

TEST_CASE("geometric sampling spreads samples more evenly than parametric", "[remesh][real]") {
  for (const char* name : {"bunny00.off", "camel.off"}) {
    INFO(name);
    const test::DomainFixture& f = test::domain_fixture(name);
    const SemiRegularHierarchy h = hierarchy_of(f.domain, 4);
    const double parametric =
        triangle_quality(remesh_level(remesh_of(f, h, 0), h, 4)).edge_length_cv;
    const double geometric =
        triangle_quality(remesh_level(remesh_of(f, h, 3), h, 4)).edge_length_cv;
    WARN(name << ": edge-length CV parametric " << parametric << ", geometric " << geometric);
    CHECK(geometric < parametric);
  }
}

}  // namespace semiwave
