// Fidelity rounds of build_base_domain: sites added where charts stretch the surface or hold too
// much of it, a valid domain after them, and no change where every chart is within the limits.
#include <algorithm>
#include <catch2/catch.hpp>
#include <string>
#include <utility>

#include "codec/encoder/base_domain/base_domain.h"
#include "codec/encoder/base_domain/chart_stretch.h"
#include "codec/encoder/mesh/mesh_io.h"
#include "tests/codec/encoder/base_domain/domain_checks.h"
#include "tests/support/test_data.h"

namespace semiwave {
namespace {

struct Worst {
  double stretch = 0, area_share = 0;
};

Worst worst_chart(const TriMesh& input, const BaseDomain& d) {
  double input_area = 0;
  for (const Triangle& t : input.triangles) {
    input_area += 0.5 * norm(cross(input.positions[t[1]] - input.positions[t[0]],
                                   input.positions[t[2]] - input.positions[t[0]]));
  }
  Worst w;
  for (const Chart& c : d.charts) {
    const ChartStretch s = chart_stretch(c);
    w.stretch = std::max(w.stretch, s.l2);
    w.area_share = std::max(w.area_share, s.surface_area * d.charts.size() / input_area);
  }
  return w;
}

struct Plain {
  TriMesh mesh;
  BaseDomain domain;  // without fidelity rounds
};

Plain plain_domain(const char* name) {
  auto mesh = read_mesh(test::real_mesh(name));
  REQUIRE(mesh.is_ok());
  auto domain = build_base_domain(mesh.value());
  REQUIRE(domain.is_ok());
  return {std::move(mesh).value(), std::move(domain).value()};
}

TEST_CASE("fidelity rounds put sites where the charts are poor, and the domain stays valid",
          "[base_domain][real]") {
  for (const char* name : {"cow.off", "elephant.off"}) {
    SECTION(name) {
      const Plain plain = plain_domain(name);
      BaseDomainOptions options;  // the encoder's limits: stretch 2, area share 2, 1x the sites
      options.fidelity.rounds = 4;
      auto faithful = build_base_domain(plain.mesh, options);
      INFO(faithful.status().to_string());
      REQUIRE(faithful.is_ok());
      test::check_domain(plain.mesh, faithful.value());

      const BaseDomain& d = faithful.value();
      CHECK(plain.domain.stats.fidelity_rounds == 0);
      CHECK(d.stats.fidelity_rounds >= 1);
      CHECK(d.stats.fidelity_sites >= 1);
      // The budget (1x the sites) bounds the sites asked for; repairs may add a few of their own.
      CHECK(d.stats.fidelity_sites <= 1.5 * plain.domain.base.vertex_count());
      CHECK(d.base.vertex_count() == plain.domain.base.vertex_count() + d.stats.fidelity_sites);
      const Worst before = worst_chart(plain.mesh, plain.domain);
      const Worst after = worst_chart(plain.mesh, d);
      INFO("stretch " << before.stretch << " -> " << after.stretch << ", area share "
                      << before.area_share << " -> " << after.area_share);
      // Both meshes have charts past both limits without the rounds.
      CHECK(before.stretch > 2);
      CHECK(before.area_share > 2);
      CHECK(after.area_share < before.area_share);
      CHECK(after.stretch <= before.stretch);
    }
  }
}

TEST_CASE("fidelity rounds change nothing when every chart is within the limits",
          "[base_domain][real]") {
  const Plain plain = plain_domain("mushroom.off");
  BaseDomainOptions options;
  options.fidelity.rounds = 3;
  options.fidelity.max_stretch = 1e9;
  options.fidelity.max_area_share = 1e9;
  auto same = build_base_domain(plain.mesh, options);
  REQUIRE(same.is_ok());
  CHECK(same.value().stats.fidelity_rounds == 0);
  CHECK(same.value().base.positions == plain.domain.base.positions);
  CHECK(same.value().base.triangles == plain.domain.base.triangles);
}

TEST_CASE("fidelity options out of range are refused", "[base_domain][errors]") {
  auto mesh = read_mesh(test::real_mesh("mushroom.off"));
  REQUIRE(mesh.is_ok());
  for (int which = 0; which < 4; ++which) {
    BaseDomainOptions options;
    options.fidelity.rounds = 1;
    if (which == 0) options.fidelity.rounds = -1;
    if (which == 1) options.fidelity.max_stretch = 0;
    if (which == 2) options.fidelity.max_area_share = -1;
    if (which == 3) options.fidelity.max_added_sites = -0.5;
    auto r = build_base_domain(mesh.value(), options);
    REQUIRE_FALSE(r.is_ok());
    CHECK(r.status().code() == StatusCode::kInvalidArgument);
  }
}

}  // namespace
}  // namespace semiwave
