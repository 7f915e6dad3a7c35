#include "codec/common/semi_regular.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <tuple>

#include "codec/common/halfedge.h"
#include "tests/support/procedural_meshes.h"

using semiwave::DomainPoint;
using semiwave::HalfedgeConnectivity;
using semiwave::SemiRegularHierarchy;
using semiwave::Triangle;
using semiwave::TriMesh;
using semiwave::Vec3;

namespace {

SemiRegularHierarchy build(const TriMesh& base, int levels) {
  auto r = SemiRegularHierarchy::build(static_cast<uint32_t>(base.positions.size()), base.triangles,
                                       levels);
  REQUIRE(r.is_ok());
  return std::move(r).value();
}

struct Topology {
  long euler = 0;
  size_t boundary_loops = 0;
  uint32_t components = 0;
  size_t edges = 0;
};

Topology topology(size_t vertex_count, const std::vector<Triangle>& triangles) {
  auto c = HalfedgeConnectivity::build(vertex_count, triangles);
  REQUIRE(c.is_ok());
  Topology t;
  t.edges = c.value().edge_count();
  t.euler = static_cast<long>(vertex_count) - static_cast<long>(t.edges) +
            static_cast<long>(triangles.size());
  t.boundary_loops = c.value().boundary_loops().size();
  c.value().face_components(&t.components);
  return t;
}

// Position of a domain point on the flat (piecewise linear) base mesh.
Vec3 flat_position(const TriMesh& base, const DomainPoint& p) {
  const Triangle& t = base.triangles[p.face];
  return (1.0 - p.u - p.v) * base.positions[t[0]] + p.u * base.positions[t[1]] +
         p.v * base.positions[t[2]];
}

// Two disjoint components: an icosahedron and a translated planar grid.
TriMesh two_components() {
  TriMesh a = semiwave::test::icosphere(0);
  const TriMesh b = semiwave::test::planar_grid(2, 3);
  const auto offset = static_cast<uint32_t>(a.positions.size());
  for (Vec3 p : b.positions) a.positions.push_back(p + Vec3{3, 0, 0});
  for (Triangle t : b.triangles)
    a.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  return a;
}

void check_hierarchy(const TriMesh& base, int levels) {
  const SemiRegularHierarchy h = build(base, levels);
  const Topology t0 = topology(base.positions.size(), base.triangles);
  const uint64_t v0 = base.positions.size(), e0 = t0.edges, f0 = base.triangles.size();
  REQUIRE(h.levels() == levels);
  CHECK(h.base_edge_count() == e0);
  for (int j = 0; j <= levels; ++j) {
    const uint64_t n = uint64_t{1} << j;
    CHECK(h.triangles(j).size() == f0 * n * n);
    CHECK(h.vertex_count(j) == v0 + e0 * (n - 1) + f0 * (n - 1) * (n - 2) / 2);
    const Topology tj = topology(h.vertex_count(j), h.triangles(j));
    CHECK(tj.euler == t0.euler);
    CHECK(tj.boundary_loops == t0.boundary_loops);
    CHECK(tj.components == t0.components);
    // Every vertex is used (no isolated vertex).
    std::vector<char> used(h.vertex_count(j), 0);
    for (const Triangle& t : h.triangles(j))
      for (uint32_t v : t) used[v] = 1;
    CHECK(std::count(used.begin(), used.end(), 0) == 0);
  }
  // Geometry on the flat base: every vertex's domain point is an exact dyadic inside its
  // face; new vertices are midpoints of their parents; parents are exactly the edges of the
  // coarser level; every triangle keeps the orientation of its base face.
  const double scale = std::ldexp(1.0, levels);
  const auto& dp = h.domain_points();
  REQUIRE(dp.size() == h.vertex_count(levels));
  std::vector<Vec3> flat(dp.size());
  std::set<std::tuple<double, double, double>> distinct;
  for (size_t i = 0; i < dp.size(); ++i) {
    REQUIRE(dp[i].face < f0);
    CHECK(dp[i].u >= 0.0);
    CHECK(dp[i].v >= 0.0);
    CHECK(dp[i].u + dp[i].v <= 1.0);
    CHECK(dp[i].u * scale == std::floor(dp[i].u * scale));
    CHECK(dp[i].v * scale == std::floor(dp[i].v * scale));
    flat[i] = flat_position(base, dp[i]);
    // Quantize to kill last-bit differences; distinct lattice points are far apart.
    distinct.emplace(std::round(flat[i].x * 1e9), std::round(flat[i].y * 1e9),
                     std::round(flat[i].z * 1e9));
  }
  CHECK(distinct.size() == dp.size());
  for (int j = 1; j <= levels; ++j) {
    const auto& parents = h.parents(j);
    REQUIRE(parents.size() == h.vertex_count(j) - h.vertex_count(j - 1));
    std::set<std::pair<uint32_t, uint32_t>> coarse_edges, split_edges;
    for (const Triangle& t : h.triangles(j - 1))
      for (int k = 0; k < 3; ++k) coarse_edges.insert(std::minmax(t[k], t[(k + 1) % 3]));
    for (size_t o = 0; o < parents.size(); ++o) {
      const auto [a, b] = parents[o];
      REQUIRE(a < h.vertex_count(j - 1));
      REQUIRE(b < h.vertex_count(j - 1));
      split_edges.insert(std::minmax(a, b));
      const Vec3 mid = 0.5 * (flat[a] + flat[b]);
      CHECK(semiwave::distance(mid, flat[h.vertex_count(j - 1) + o]) < 1e-12);
    }
    CHECK(split_edges == coarse_edges);
  }
  // Orientation: each finest triangle's flat normal agrees with its base face's normal
  // (the face named by its interior point: the triangle's centroid lies in one base face).
  const uint64_t per_face = uint64_t{1} << (2 * levels);
  for (size_t f = 0; f < h.triangles(levels).size(); ++f) {
    const Triangle& t = h.triangles(levels)[f];
    const Triangle& bt = base.triangles[f / per_face];  // triangles are grouped by base face
    const Vec3 bn = cross(base.positions[bt[1]] - base.positions[bt[0]],
                          base.positions[bt[2]] - base.positions[bt[0]]);
    const Vec3 n = cross(flat[t[1]] - flat[t[0]], flat[t[2]] - flat[t[0]]);
    CHECK(dot(n, bn) > 0.0);
  }
}

}  // namespace

TEST_CASE("semi-regular counts, topology, midpoints and orientation", "[semi_regular]") {
  SECTION("icosahedron") { check_hierarchy(semiwave::test::icosphere(0), 4); }
  SECTION("torus") { check_hierarchy(semiwave::test::torus(6, 4), 3); }
  SECTION("planar grid with boundary") { check_hierarchy(semiwave::test::planar_grid(3, 2), 4); }
  SECTION("several components") { check_hierarchy(two_components(), 3); }
  SECTION("level 0 only") { check_hierarchy(semiwave::test::torus(5, 3), 0); }
}

TEST_CASE("semi-regular levels are prefixes of finer levels", "[semi_regular]") {
  const TriMesh base = semiwave::test::torus(5, 4);
  const SemiRegularHierarchy h3 = build(base, 3);
  const SemiRegularHierarchy h5 = build(base, 5);
  for (int j = 0; j <= 3; ++j) {
    CHECK(h3.vertex_count(j) == h5.vertex_count(j));
    CHECK(h3.triangles(j) == h5.triangles(j));
    if (j > 0) CHECK(h3.parents(j) == h5.parents(j));
  }
  // Domain points of a vertex agree across the two builds (same face, same u, v).
  for (uint32_t i = 0; i < h3.vertex_count(3); ++i) {
    CHECK(h3.domain_points()[i].face == h5.domain_points()[i].face);
    CHECK(h3.domain_points()[i].u == h5.domain_points()[i].u);
    CHECK(h3.domain_points()[i].v == h5.domain_points()[i].v);
  }
}

TEST_CASE("semi-regular build is deterministic", "[semi_regular]") {
  const TriMesh base = semiwave::test::icosphere(1);
  const SemiRegularHierarchy a = build(base, 3), b = build(base, 3);
  for (int j = 0; j <= 3; ++j) {
    CHECK(a.triangles(j) == b.triangles(j));
    CHECK(a.parents(j) == b.parents(j));
  }
  for (size_t i = 0; i < a.domain_points().size(); ++i) {
    CHECK(a.domain_points()[i].face == b.domain_points()[i].face);
    CHECK(a.domain_points()[i].u == b.domain_points()[i].u);
    CHECK(a.domain_points()[i].v == b.domain_points()[i].v);
  }
}

TEST_CASE("semi-regular vertex order follows the specified rule", "[semi_regular]") {
  // One triangle, level 2: base 0,1,2; level 1: edges 0 (0->1), 1 (1->2), 2 (2->0);
  // level 2: edge points in canonical order, then the 3 interior points (rows v = 1/4, 2/4).
  const std::vector<Triangle> tri = {{0, 1, 2}};
  auto r = SemiRegularHierarchy::build(3, tri, 2);
  REQUIRE(r.is_ok());
  const auto& dp = r.value().domain_points();
  const std::vector<std::pair<double, double>> expected = {
      {0, 0},       {1, 0},      {0, 1},                                            // base
      {0.5, 0},     {0.5, 0.5},  {0, 0.5},                                          // level 1
      {0.25, 0},    {0.75, 0},   {0.75, 0.25}, {0.25, 0.75}, {0, 0.75}, {0, 0.25},  // edges
      {0.25, 0.25}, {0.5, 0.25}, {0.25, 0.5}};                                      // interior
  REQUIRE(dp.size() == expected.size());
  for (size_t i = 0; i < dp.size(); ++i) {
    CHECK(dp[i].u == expected[i].first);
    CHECK(dp[i].v == expected[i].second);
  }
}

TEST_CASE("semi-regular build rejects bad bases and honours the face limit", "[semi_regular]") {
  const TriMesh base = semiwave::test::icosphere(0);  // 20 faces
  auto over = SemiRegularHierarchy::build(12, base.triangles, 3, 20 * 64 - 1);
  REQUIRE(!over.is_ok());
  CHECK(over.status().code() == semiwave::StatusCode::kLimitExceeded);
  auto exact = SemiRegularHierarchy::build(12, base.triangles, 3, 20 * 64);
  CHECK(exact.is_ok());
  // An absurd level count is refused at once (no allocation, no overflow).
  auto absurd = SemiRegularHierarchy::build(12, base.triangles, 1000000);
  REQUIRE(!absurd.is_ok());
  CHECK(absurd.status().code() == semiwave::StatusCode::kLimitExceeded);
  // Non-manifold edge: three faces on edge (0, 1).
  const std::vector<Triangle> fan = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  auto bad = SemiRegularHierarchy::build(5, fan, 1);
  REQUIRE(!bad.is_ok());
  CHECK(bad.status().code() == semiwave::StatusCode::kInvalidMesh);
  auto isolated = SemiRegularHierarchy::build(13, base.triangles, 1);
  REQUIRE(!isolated.is_ok());
  CHECK(isolated.status().code() == semiwave::StatusCode::kInvalidMesh);
  auto out_of_range = SemiRegularHierarchy::build(5, base.triangles, 1);
  CHECK(!out_of_range.is_ok());
  auto empty = SemiRegularHierarchy::build(0, {}, 1);
  CHECK(!empty.is_ok());
  auto negative = SemiRegularHierarchy::build(12, base.triangles, -1);
  CHECK(negative.status().code() == semiwave::StatusCode::kInvalidArgument);
}
