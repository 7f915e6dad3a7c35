#include "codec/encoder/remesh/base_correspondence.h"

#include <catch2/catch.hpp>
#include <cstdint>
#include <utility>
#include <vector>

#include "codec/encoder/mesh/procedural_meshes.h"

namespace semiwave {
namespace {

// `base` with vertex i renamed to n-1-i, faces reversed and rotated, every position moved by
// `offset`: what Draco's reordering and quantization can return.
TriMesh scrambled(const TriMesh& base, const Vec3& offset) {
  const auto n = static_cast<uint32_t>(base.positions.size());
  TriMesh out;
  out.positions.resize(n);
  for (uint32_t i = 0; i < n; ++i) out.positions[n - 1 - i] = base.positions[i] + offset;
  for (size_t k = base.triangles.size(); k-- > 0;) {
    const Triangle& t = base.triangles[k];
    out.triangles.push_back({n - 1 - t[1], n - 1 - t[2], n - 1 - t[0]});
  }
  return out;
}

// The map must send every scrambled face to the face it came from, corner for corner.
void check_is_the_scrambling(const TriMesh& base, const TriMesh& decoded, const BaseFaceMap& map) {
  const auto n = static_cast<uint32_t>(base.positions.size());
  REQUIRE(map.domain_face.size() == decoded.triangles.size());
  for (size_t f = 0; f < decoded.triangles.size(); ++f) {
    const Triangle& d = base.triangles[map.domain_face[f]];
    for (int k = 0; k < 3; ++k) CHECK(d[map.corner[f][k]] == n - 1 - decoded.triangles[f][k]);
  }
}

}  // namespace

TEST_CASE("base vertices closer than the tolerance are told apart by connectivity",
          "[remesh][correspondence]") {
  TriMesh base = icosphere(2);
  // Pull vertex 0's first neighbour to within 1/100 of the tolerance of vertex 0 (a pair of
  // sites inside one Draco quantization cell, as ChineseDragon-10kv's base has at 10 bits).
  const double tolerance = 0.05;
  uint32_t neighbour = UINT32_MAX;
  for (const Triangle& t : base.triangles) {
    for (int k = 0; k < 3; ++k)
      if (t[k] == 0) neighbour = t[(k + 1) % 3];
  }
  REQUIRE(neighbour != UINT32_MAX);
  base.positions[neighbour] = base.positions[0] + Vec3{0.0005, 0, 0};
  const TriMesh decoded = scrambled(base, Vec3{0.0004, -0.0003, 0.0002});

  auto map = match_base_meshes(base, decoded, tolerance);
  INFO(map.status().to_string());
  REQUIRE(map.is_ok());
  check_is_the_scrambling(base, decoded, map.value());

  SECTION("a decoded vertex with no domain vertex in reach is refused") {
    TriMesh moved = decoded;
    moved.positions[5] = moved.positions[5] + Vec3{1, 0, 0};
    CHECK_FALSE(match_base_meshes(base, moved, tolerance).is_ok());
  }
  SECTION("a decoded mesh with different faces is refused") {
    TriMesh flipped = decoded;
    std::swap(flipped.triangles[3][0], flipped.triangles[3][1]);
    CHECK_FALSE(match_base_meshes(base, flipped, tolerance).is_ok());
  }
}

TEST_CASE("a well-spread base matches by position alone", "[remesh][correspondence]") {
  const TriMesh base = icosphere(1);
  const TriMesh decoded = scrambled(base, Vec3{1e-4, 1e-4, -1e-4});
  auto map = match_base_meshes(base, decoded, 1e-3);
  REQUIRE(map.is_ok());
  check_is_the_scrambling(base, decoded, map.value());
}

}  // namespace semiwave
