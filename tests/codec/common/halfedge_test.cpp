#include "codec/common/halfedge.h"

#include <catch2/catch.hpp>

#include "tests/support/procedural_meshes.h"

using semiwave::HalfedgeConnectivity;
using semiwave::TriMesh;

namespace {

HalfedgeConnectivity build(const TriMesh& m) {
  auto r = HalfedgeConnectivity::build(m.positions.size(), m.triangles);
  REQUIRE(r.is_ok());
  return std::move(r).value();
}

}  // namespace

TEST_CASE("closed icosphere: Euler characteristic 2, valences, no boundary", "[halfedge]") {
  const TriMesh m = semiwave::test::icosphere(2);
  const HalfedgeConnectivity c = build(m);
  const long v = static_cast<long>(m.positions.size());
  const long e = static_cast<long>(c.edge_count());
  const long f = static_cast<long>(m.triangles.size());
  CHECK(v - e + f == 2);
  CHECK(c.boundary_loops().empty());
  // The 12 icosahedron corners keep valence 5, every other vertex has 6.
  int five = 0;
  for (uint32_t i = 0; i < v; ++i) {
    const uint32_t val = c.valence(i);
    CHECK((val == 5 || val == 6));
    five += val == 5;
    // twin(twin(h)) == h around every vertex
    for (uint32_t h : c.outgoing_halfedges(i)) CHECK(c.twin(c.twin(h)) == h);
  }
  CHECK(five == 12);
  uint32_t components = 0;
  c.face_components(&components);
  CHECK(components == 1);
}

TEST_CASE("torus: Euler characteristic 0", "[halfedge]") {
  const TriMesh m = semiwave::test::torus(12, 8);
  const HalfedgeConnectivity c = build(m);
  CHECK(static_cast<long>(m.positions.size()) - static_cast<long>(c.edge_count()) +
            static_cast<long>(m.triangles.size()) ==
        0);
}

TEST_CASE("planar grid: one boundary loop through every border vertex, ordered rings",
          "[halfedge]") {
  const TriMesh m = semiwave::test::planar_grid(4, 3);
  const HalfedgeConnectivity c = build(m);
  const auto loops = c.boundary_loops();
  REQUIRE(loops.size() == 1);
  CHECK(loops[0].size() == 2 * (4 + 3));
  // Corner (0,0) has neighbours (1,0), (1,1), (0,1) in counter-clockwise order.
  const auto ring = c.one_ring(0);
  REQUIRE(ring.size() == 3);
  CHECK(ring[0] == 1);
  CHECK(ring[1] == 6);
  CHECK(ring[2] == 5);
  CHECK(c.is_boundary_vertex(0));
  CHECK_FALSE(c.is_boundary_vertex(6));
}

TEST_CASE("non-manifold input is refused with the offending element", "[halfedge]") {
  SECTION("three faces on one edge") {
    const std::vector<semiwave::Triangle> t = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
    auto r = HalfedgeConnectivity::build(5, t);
    REQUIRE_FALSE(r.is_ok());
    CHECK(r.status().message().find("edge") != std::string::npos);
  }
  SECTION("two fans touching at a vertex (bow tie)") {
    const std::vector<semiwave::Triangle> t = {{0, 1, 2}, {0, 3, 4}};
    auto r = HalfedgeConnectivity::build(5, t);
    REQUIRE_FALSE(r.is_ok());
    CHECK(r.status().message().find("vertex 0") != std::string::npos);
  }
  SECTION("inconsistent orientation") {
    const std::vector<semiwave::Triangle> t = {{0, 1, 2}, {0, 1, 3}};
    auto r = HalfedgeConnectivity::build(4, t);
    REQUIRE_FALSE(r.is_ok());
  }
}

TEST_CASE("from_twins gives build()'s adjacency: edges, outgoing halfedges, loops", "[halfedge]") {
  for (const TriMesh& m :
       {semiwave::icosphere(2), semiwave::torus(12, 6), semiwave::planar_grid(7, 5, 0.3, 3)}) {
    const HalfedgeConnectivity built = build(m);
    std::vector<uint32_t> twins(built.halfedge_count());
    for (uint32_t h = 0; h < twins.size(); ++h) twins[h] = built.twin(h);
    const HalfedgeConnectivity given =
        HalfedgeConnectivity::from_twins(m.positions.size(), m.triangles, twins);
    REQUIRE(given.edge_count() == built.edge_count());
    REQUIRE(given.vertex_count() == built.vertex_count());
    for (uint32_t h = 0; h < twins.size(); ++h) {
      CHECK(given.twin(h) == built.twin(h));
      CHECK(given.edge(h) == built.edge(h));
    }
    for (uint32_t e = 0; e < built.edge_count(); ++e) {
      CHECK(given.edge_halfedge(e) == built.edge_halfedge(e));
    }
    for (uint32_t v = 0; v < built.vertex_count(); ++v) {
      CHECK(given.outgoing(v) == built.outgoing(v));
      CHECK(given.one_ring(v) == built.one_ring(v));
    }
    CHECK(given.boundary_loops() == built.boundary_loops());
  }
}
