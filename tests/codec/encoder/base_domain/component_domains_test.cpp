// build_base_domain_for_any_mesh: the path each component takes (Voronoi as it is, Voronoi on
// the component split 1-to-4, identity), and that every path meets the BaseDomain contract.
#include "codec/encoder/base_domain/component_domains.h"

#include <catch2/catch.hpp>
#include <string>

#include "codec/encoder/mesh/mesh_io.h"
#include "tests/codec/encoder/base_domain/domain_checks.h"
#include "tests/support/procedural_meshes.h"
#include "tests/support/test_data.h"

namespace semiwave {
namespace {

TriMesh translated(TriMesh m, const Vec3& by) {
  for (Vec3& p : m.positions) p += by;
  return m;
}

TriMesh concatenate(const TriMesh& a, const TriMesh& b) {
  TriMesh m = a;
  const auto offset = static_cast<uint32_t>(a.positions.size());
  m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
  for (const Triangle& t : b.triangles) {
    m.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  return m;
}

TEST_CASE("split_at_midpoints keeps the surface and the original vertices", "[base_domain]") {
  const TriMesh in = test::icosphere(1);
  const TriMesh out = split_at_midpoints(in);
  CHECK(out.face_count() == 4 * in.face_count());
  CHECK(out.vertex_count() == in.vertex_count() + 3 * in.face_count() / 2);  // V + E, closed
  for (size_t v = 0; v < in.vertex_count(); ++v) CHECK(out.positions[v] == in.positions[v]);
  CHECK(surface_area(out) == Approx(surface_area(in)).epsilon(1e-12));
  const test::Topology a = test::topology_of(in), b = test::topology_of(out);
  CHECK(a.genus == b.genus);
  CHECK(a.components == b.components);
}

TEST_CASE("a cube is its own base mesh", "[base_domain]") {
  const TriMesh c = test::unit_cube();
  auto domain = build_base_domain_for_any_mesh(c);
  REQUIRE(domain.is_ok());
  const BaseDomain& d = domain.value();
  REQUIRE(d.components.size() == 1);
  CHECK(d.components[0].path == DomainPath::kIdentity);
  CHECK(d.components[0].base_faces == 12);
  CHECK(d.base.positions == c.positions);
  CHECK(d.base.triangles == c.triangles);
  for (const Chart& chart : d.charts) CHECK(chart.triangles.size() == 1);
  test::check_domain(c, d);
}

TEST_CASE("a torus too coarse to tile gets a Voronoi domain of its refinement", "[base_domain]") {
  const TriMesh t = test::torus(12, 4);  // 96 faces: tiles cannot go around the tube
  auto as_is = build_base_domain(t);
  REQUIRE_FALSE(as_is.is_ok());
  DomainFallbackOptions fallback;
  fallback.coarse_component_faces = 0;  // the default codes a component this coarse as it is
  auto domain = build_base_domain_for_any_mesh(t, {}, fallback);
  INFO(domain.status().to_string());
  REQUIRE(domain.is_ok());
  const BaseDomain& d = domain.value();
  REQUIRE(d.components.size() == 1);
  CHECK(d.components[0].path == DomainPath::kVoronoiRefined);
  CHECK(d.components[0].refinements >= 1);
  CHECK_FALSE(d.components[0].fallback_reason.empty());
  CHECK(test::topology_of(d.base).genus == 1);
  test::check_domain(t, d);
}

TEST_CASE("a coarse component that does not tile is its own base mesh", "[base_domain]") {
  const TriMesh t = test::torus(12, 4);
  auto domain = build_base_domain_for_any_mesh(t);
  REQUIRE(domain.is_ok());
  REQUIRE(domain.value().components.size() == 1);
  CHECK(domain.value().components[0].path == DomainPath::kIdentity);
  CHECK(domain.value().components[0].fallback_reason.find("as it is") != std::string::npos);
  test::check_domain(t, domain.value());
}

TEST_CASE("components take their own paths and merge into one domain", "[base_domain]") {
  const TriMesh sphere = test::icosphere(3);
  const TriMesh both = concatenate(sphere, translated(test::unit_cube(), {3, 0, 0}));
  auto domain = build_base_domain_for_any_mesh(both);
  INFO(domain.status().to_string());
  REQUIRE(domain.is_ok());
  const BaseDomain& d = domain.value();
  REQUIRE(d.components.size() == 2);
  CHECK(d.components[0].path == DomainPath::kVoronoi);
  CHECK(d.components[0].input_faces == sphere.face_count());
  CHECK(d.components[1].path == DomainPath::kIdentity);
  CHECK(d.components[1].base_faces == 12);
  CHECK(d.base.face_count() == d.components[0].base_faces + 12);
  test::check_domain(both, d);
}

TEST_CASE("a mesh that tiles gets exactly build_base_domain's domain", "[base_domain]") {
  const TriMesh sphere = test::icosphere(3);
  auto plain = build_base_domain(sphere);
  auto any = build_base_domain_for_any_mesh(sphere);
  REQUIRE(plain.is_ok());
  REQUIRE(any.is_ok());
  CHECK(any.value().base.positions == plain.value().base.positions);
  CHECK(any.value().base.triangles == plain.value().base.triangles);
  CHECK(any.value().charts.size() == plain.value().charts.size());
  REQUIRE(any.value().components.size() == 1);
  CHECK(any.value().components[0].path == DomainPath::kVoronoi);
  CHECK(any.value().components[0].base_faces == plain.value().base.face_count());
}

TEST_CASE("non-manifold input is refused, not answered by a fallback", "[base_domain]") {
  TriMesh book = test::unit_cube();
  book.positions.push_back({0.5, 0.5, 2});
  book.triangles.push_back({0, 1, 8});  // a third face on edge (0, 1)
  auto domain = build_base_domain_for_any_mesh(book);
  REQUIRE_FALSE(domain.is_ok());
  CHECK(domain.status().code() == StatusCode::kInvalidMesh);
}

}  // namespace
}  // namespace semiwave
