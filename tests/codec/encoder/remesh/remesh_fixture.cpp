#include "tests/codec/encoder/remesh/remesh_fixture.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <memory>

#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/remesh/chart_bvh.h"
#include "tests/support/test_data.h"

namespace semiwave::test {

const DomainFixture& domain_fixture(const std::string& name) {
  static std::map<std::string, std::unique_ptr<DomainFixture>> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return *it->second;
  auto input = read_mesh(real_mesh(name));
  REQUIRE(input.is_ok());
  auto domain = build_base_domain(input.value());
  INFO(name << ": " << domain.status().to_string());
  REQUIRE(domain.is_ok());
  auto fixture =
      std::make_unique<DomainFixture>(std::move(input).value(), std::move(domain).value());
  return *cache.emplace(name, std::move(fixture)).first->second;
}

SemiRegularHierarchy hierarchy_of(const BaseDomain& d, int levels) {
  auto h = SemiRegularHierarchy::build(static_cast<uint32_t>(d.base.positions.size()),
                                       d.base.triangles, levels);
  REQUIRE(h.is_ok());
  return std::move(h).value();
}

double worst_distance_to_input(const DomainFixture& f, const std::vector<Vec3>& positions) {
  Chart input;
  input.xyz = f.input.positions;
  input.uv.assign(f.input.positions.size(), Vec2{});
  input.triangles = f.input.triangles;
  const ChartBvh bvh(input);
  double worst = 0;
  for (const Vec3& p : positions) {
    REQUIRE(is_finite(p));
    double d2 = 0;
    bvh.closest(p, &d2);
    worst = std::max(worst, std::sqrt(d2));
  }
  return worst;
}

}  // namespace semiwave::test
