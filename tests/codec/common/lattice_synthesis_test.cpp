// The decoder's lattice synthesis against the explicit stencils (synthesize_level, which the
// encoder's closed loop runs): bit for bit, on closed and open bases, every transform, with
// random coefficients, any thread count; and the layout's numbering against the hierarchy's.
#include "codec/common/lattice_synthesis.h"

#include <catch2/catch.hpp>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "codec/common/semi_regular.h"
#include "codec/common/semi_regular_layout.h"
#include "codec/common/wavelet.h"
#include "codec/encoder/mesh/mesh_repair.h"
#include "tests/support/procedural_meshes.h"
#include "tests/support/test_data.h"

using namespace semiwave;

namespace {

struct Base {
  std::string name;
  TriMesh mesh;
  int levels;
};

// Bases with every kind of vertex: valence 5 (icosphere), 3 to 6 (cube), all regular
// (torus), open with boundary corners of valence 1 to 3 (grids, one triangle).
std::vector<Base> procedural_bases() {
  TriMesh triangle;
  triangle.positions = {{0, 0, 0}, {1, 0, 0.1}, {0, 1, 0.2}};
  triangle.triangles = {{0, 1, 2}};
  return {{"icosphere(0)", test::icosphere(0), 5},
          {"icosphere(1)", test::icosphere(1), 3},
          {"cube", test::unit_cube(), 4},
          {"torus", test::torus(6, 4), 3},
          {"grid 3x2", test::planar_grid(3, 2, 0.2), 4},
          {"grid 1x1", test::planar_grid(1, 1), 3},
          {"triangle", triangle, 4}};
}

// Each coordinate moved a little, so no two stencils see the same geometry.
std::vector<Vec3> jittered(const std::vector<Vec3>& p, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  std::vector<Vec3> out = p;
  for (Vec3& v : out) v += Vec3{u(rng), u(rng), u(rng)};
  return out;
}

QuantizedLevel random_level(size_t count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> q(-12, 12);
  QuantizedLevel l;
  l.steps = {0.004, 0.008};
  for (auto* c : {&l.normal, &l.tangent, &l.bitangent}) {
    c->resize(count);
    for (int32_t& x : *c) x = rng() % 3 == 0 ? q(rng) : 0;  // mostly zeros, like real layers
  }
  return l;
}

bool bitwise_equal(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

// Synthesizes every level both ways from the same coarse positions; returns the levels.
void check_transform(const TriMesh& base, int levels, WaveletTransform transform) {
  const auto v0 = static_cast<uint32_t>(base.positions.size());
  auto hierarchy = SemiRegularHierarchy::build(v0, base.triangles, levels);
  auto layout = SemiRegularLayout::build(v0, base.triangles, levels);
  REQUIRE(hierarchy.is_ok());
  REQUIRE(layout.is_ok());
  std::vector<Vec3> coarse = jittered(base.positions, 7);
  for (int j = 1; j <= levels; ++j) {
    INFO("level " << j);
    auto stencil = build_level_stencil(transform, hierarchy.value(), j);
    REQUIRE(stencil.is_ok());
    const QuantizedLevel q = random_level(stencil.value().new_count(), 100 + j);
    std::vector<Vec3> local, expect, got, threaded;
    REQUIRE(dequantize_level(q, &local).is_ok());
    REQUIRE(
        synthesize_level(stencil.value(), WaveletUpdate::kNone, coarse, local, &expect).is_ok());
    const LevelCoefficients c{q.normal.data(), q.tangent.data(), q.bitangent.data(), q.steps};
    REQUIRE(synthesize_lattice_level(layout.value(), transform, j, coarse, c, &got).is_ok());
    CHECK(bitwise_equal(got, expect));
    REQUIRE(
        synthesize_lattice_level(layout.value(), transform, j, coarse, c, &threaded, 3).is_ok());
    CHECK(bitwise_equal(threaded, expect));
    // Zero coefficients (the predicted levels) as zero details.
    std::vector<Vec3> zero_expect, zero_got;
    const std::vector<Vec3> zeros(stencil.value().new_count());
    REQUIRE(synthesize_level(stencil.value(), WaveletUpdate::kNone, coarse, zeros, &zero_expect)
                .is_ok());
    REQUIRE(synthesize_lattice_level(layout.value(), transform, j, coarse, LevelCoefficients{},
                                     &zero_got)
                .is_ok());
    CHECK(bitwise_equal(zero_got, zero_expect));
    coarse = std::move(expect);
  }
}

constexpr WaveletTransform kTransforms[] = {
    WaveletTransform::kLinear,     WaveletTransform::kLoop,
    WaveletTransform::kButterfly,  WaveletTransform::kButterflyNormal,
    WaveletTransform::kLoopCrease, WaveletTransform::kButterflyNormalCrease};

}  // namespace

TEST_CASE("lattice synthesis equals synthesize_level bit for bit", "[lattice]") {
  for (const Base& b : procedural_bases()) {
    for (WaveletTransform t : kTransforms) {
      INFO(b.name << ", transform " << static_cast<int>(t));
      check_transform(b.mesh, b.levels, t);
    }
  }
}

TEST_CASE("lattice synthesis on dev meshes taken as bases (irregular everywhere, boundaries)",
          "[lattice][dev]") {
  for (const char* name : {"mushroom.off", "fandisk.off", "elephant.off", "bones.off"}) {
    auto mesh = read_mesh_for_codec(test::real_mesh(name));
    REQUIRE(mesh.is_ok());
    for (WaveletTransform t : {WaveletTransform::kButterflyNormal, WaveletTransform::kLoopCrease}) {
      INFO(name << ", transform " << static_cast<int>(t));
      check_transform(mesh.value(), 2, t);
    }
  }
}

TEST_CASE("lattice synthesis: threads do not change a bit", "[lattice][threads]") {
  const TriMesh base = test::icosphere(1);
  auto layout =
      SemiRegularLayout::build(static_cast<uint32_t>(base.positions.size()), base.triangles, 4);
  REQUIRE(layout.is_ok());
  std::vector<Vec3> coarse = jittered(base.positions, 3);
  for (int j = 1; j <= 4; ++j) {
    const uint32_t count = layout.value().vertex_count(j) - layout.value().vertex_count(j - 1);
    const QuantizedLevel q = random_level(count, 40 + j);
    const LevelCoefficients c{q.normal.data(), q.tangent.data(), q.bitangent.data(), q.steps};
    std::vector<Vec3> one;
    REQUIRE(synthesize_lattice_level(layout.value(), WaveletTransform::kButterflyNormal, j, coarse,
                                     c, &one, 1)
                .is_ok());
    for (int threads : {2, 5, 80, 1000}) {
      std::vector<Vec3> many;
      REQUIRE(synthesize_lattice_level(layout.value(), WaveletTransform::kButterflyNormal, j,
                                       coarse, c, &many, threads)
                  .is_ok());
      CHECK(bitwise_equal(many, one));
    }
    coarse = std::move(one);
  }
}

TEST_CASE("lattice synthesis: bad arguments and non-finite output", "[lattice]") {
  const TriMesh base = test::icosphere(0);
  auto layout = SemiRegularLayout::build(12, base.triangles, 2);
  REQUIRE(layout.is_ok());
  std::vector<Vec3> fine;
  const LevelCoefficients zero;
  CHECK(synthesize_lattice_level(layout.value(), WaveletTransform::kLoop, 0, base.positions, zero,
                                 &fine)
            .code() == StatusCode::kInvalidArgument);
  CHECK(synthesize_lattice_level(layout.value(), WaveletTransform::kLoop, 3, base.positions, zero,
                                 &fine)
            .code() == StatusCode::kInvalidArgument);
  CHECK(synthesize_lattice_level(layout.value(), WaveletTransform::kLoop, 2, base.positions, zero,
                                 &fine)
            .code() == StatusCode::kInvalidArgument);
  CHECK(synthesize_lattice_level(layout.value(), static_cast<WaveletTransform>(9), 1,
                                 base.positions, zero, &fine)
            .code() == StatusCode::kInvalidArgument);
  std::vector<Vec3> huge = base.positions;
  huge[0].x = std::numeric_limits<double>::infinity();
  CHECK(synthesize_lattice_level(layout.value(), WaveletTransform::kButterfly, 1, huge, zero, &fine)
            .code() == StatusCode::kMalformedInput);
}

TEST_CASE("layout: the hierarchy's numbering, triangles and counts", "[lattice][layout]") {
  for (const Base& b : procedural_bases()) {
    INFO(b.name);
    const auto v0 = static_cast<uint32_t>(b.mesh.positions.size());
    auto hierarchy = SemiRegularHierarchy::build(v0, b.mesh.triangles, b.levels);
    auto layout = SemiRegularLayout::build(v0, b.mesh.triangles, b.levels);
    REQUIRE(hierarchy.is_ok());
    REQUIRE(layout.is_ok());
    CHECK(layout.value().base_edge_count() == hierarchy.value().base_edge_count());
    for (int j = 0; j <= b.levels; ++j) {
      CHECK(layout.value().vertex_count(j) == hierarchy.value().vertex_count(j));
      const auto& expect = hierarchy.value().triangles(j);
      REQUIRE(layout.value().face_count(j) == expect.size());
      std::vector<uint32_t> got(3 * expect.size());
      layout.value().write_triangles(j, got.data());
      CHECK(std::memcmp(got.data(), expect.data(), got.size() * sizeof(uint32_t)) == 0);
    }
  }
}

TEST_CASE("layout: refuses what the hierarchy refuses, with its messages", "[lattice][layout]") {
  const TriMesh base = test::icosphere(0);
  const std::vector<Triangle> fan = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}, {0, 1, 3}};
  struct Case {
    uint32_t vertices;
    std::vector<Triangle> triangles;
    int levels;
    uint64_t max_faces;
  };
  for (const Case& c : {Case{12, base.triangles, 3, 20 * 64 - 1}, Case{12, base.triangles, -1, 64},
                        Case{5, fan, 1, 1u << 26}, Case{13, base.triangles, 1, 1u << 26},
                        Case{5, base.triangles, 1, 1u << 26}, Case{0, {}, 1, 1u << 26}}) {
    auto h = SemiRegularHierarchy::build(c.vertices, c.triangles, c.levels, c.max_faces);
    auto l = SemiRegularLayout::build(c.vertices, c.triangles, c.levels, c.max_faces);
    REQUIRE(!h.is_ok());
    REQUIRE(!l.is_ok());
    CHECK(l.status().code() == h.status().code());
    CHECK(l.status().message() == h.status().message());
  }
}
