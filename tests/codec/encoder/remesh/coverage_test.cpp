// Coverage and chart stretch (remesh_quality.h) on data whose answers are known.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "codec/common/semi_regular.h"
#include "codec/encoder/base_domain/component_domains.h"
#include "codec/encoder/base_domain/surface_locator.h"
#include "codec/encoder/mesh/procedural_meshes.h"
#include "codec/encoder/metric/surface_distance.h"
#include "codec/encoder/remesh/remesh.h"
#include "codec/encoder/remesh/remesh_quality.h"

namespace semiwave {
namespace {

// The canonical triangle split into n^2 triangles, xyz = map(u, v).
template <typename Map>
Chart grid_chart(int n, Map map) {
  Chart c;
  std::vector<std::vector<uint32_t>> index(n + 1);
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i + j <= n; ++i) {
      const Vec2 uv{static_cast<double>(i) / n, static_cast<double>(j) / n};
      index[j].push_back(static_cast<uint32_t>(c.uv.size()));
      c.uv.push_back(uv);
      c.xyz.push_back(map(uv));
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i + j < n; ++i) {
      c.triangles.push_back({index[j][i], index[j][i + 1], index[j + 1][i]});
      if (i + j + 1 < n) {
        c.triangles.push_back({index[j][i + 1], index[j + 1][i + 1], index[j + 1][i]});
      }
    }
  }
  return c;
}

}  // namespace

TEST_CASE("chart stretch: isometric 1, scaled by 2 in u as Sander et al. predict",
          "[remesh][coverage]") {
  const Chart flat = grid_chart(8, [](Vec2 p) { return Vec3{p.x, p.y, 0}; });
  ChartStretch s = chart_stretch(flat, StretchDomain::kCanonical);
  CHECK(s.l2 == Approx(1).epsilon(1e-12));
  CHECK(s.linf == Approx(1).epsilon(1e-12));
  CHECK(s.linf_p95 == Approx(1).epsilon(1e-12));
  CHECK(s.surface_area == Approx(0.5));

  // xyz = (2u, v): Jacobian diag(2, 1), L2^2 = (4 + 1) / 2, Gamma = 2, surface / domain area = 2;
  // normalized: L2 = sqrt(5/2 / 2) = sqrt(5) / 2, Linf = 2 / sqrt(2) = sqrt(2).
  const Chart scaled = grid_chart(8, [](Vec2 p) { return Vec3{2 * p.x, p.y, 0}; });
  s = chart_stretch(scaled, StretchDomain::kCanonical);
  CHECK(s.l2 == Approx(std::sqrt(5.0) / 2).epsilon(1e-12));
  CHECK(s.linf == Approx(std::sqrt(2.0)).epsilon(1e-12));
  CHECK(s.linf_p95 == Approx(std::sqrt(2.0)).epsilon(1e-12));

  // A chart's size does not enter: the same map scaled by 7 in 3D scores the same.
  const Chart big = grid_chart(8, [](Vec2 p) { return Vec3{14 * p.x, 7 * p.y, 0}; });
  CHECK(chart_stretch(big, StretchDomain::kCanonical).l2 == Approx(std::sqrt(5.0) / 2));

  // A flat equilateral face at its dyadic points: 1 from the equilateral domain; from the
  // canonical uv, the right isoceles triangle's anisotropy: L2 = (4/3)^(1/4), Linf = 3^(1/4).
  const double h = std::sqrt(3.0) / 2;
  const Chart equilateral = grid_chart(8, [h](Vec2 p) {
    return Vec3{3 * (p.x + 0.5 * p.y), 0, 3 * h * p.y};
  });
  s = chart_stretch(equilateral);
  CHECK(s.l2 == Approx(1).epsilon(1e-12));
  CHECK(s.linf == Approx(1).epsilon(1e-12));
  s = chart_stretch(equilateral, StretchDomain::kCanonical);
  CHECK(s.l2 == Approx(std::pow(4.0 / 3.0, 0.25)).epsilon(1e-12));
  CHECK(s.linf == Approx(std::pow(3.0, 0.25)).epsilon(1e-12));

  // Curved (a cylinder patch, developable): still isometric when the map is arclength.
  const Chart cylinder = grid_chart(64, [](Vec2 p) {
    return Vec3{std::cos(p.x), std::sin(p.x), p.y};
  });
  s = chart_stretch(cylinder, StretchDomain::kCanonical);
  CHECK(s.l2 == Approx(1).epsilon(1e-3));
  CHECK(s.linf == Approx(1).epsilon(1e-3));
}

TEST_CASE("remesh_coverage aggregates per face: max, RMS, worst faces, correlation",
          "[remesh][coverage]") {
  // Three charts: isometric, scaled 2x in u, scaled 3x in u (L2 = sqrt(5)/2, sqrt(10)/(2
  // sqrt(1.5))).
  std::vector<Chart> charts = {
      grid_chart(4,
                 [](Vec2 p) {
                   return Vec3{p.x, p.y, 0};
                 }),
      grid_chart(4,
                 [](Vec2 p) {
                   return Vec3{2 * p.x, p.y, 1};
                 }),
      grid_chart(4,
                 [](Vec2 p) {
                   return Vec3{3 * p.x, p.y, 2};
                 }),
  };
  const CoverageSamples samples = sample_charts(charts, 6000, 7);
  REQUIRE(samples.points.size() == 3 * 15 + 6000);  // 15 vertices per chart, then the random
  size_t on[3] = {0, 0, 0};
  for (size_t i = 45; i < samples.points.size(); ++i) ++on[samples.face[i]];
  // Area-proportional: areas 0.5, 1, 1.5 of 3.
  CHECK(on[0] == Approx(1000).margin(150));
  CHECK(on[2] == Approx(3000).margin(150));
  // Distances: face f at constant (f + 1) * 0.01, doubled at the vertices (max only).
  std::vector<double> distances(samples.points.size());
  for (size_t i = 0; i < distances.size(); ++i) {
    distances[i] = (samples.face[i] + 1) * 0.01 * (samples.random[i] ? 1 : 2);
  }
  const RemeshCoverage c = remesh_coverage(charts, samples, distances, 0.5, 2.7);
  REQUIRE(c.faces.size() == 3);
  CHECK(c.faces[1].rms == Approx(0.04));
  CHECK(c.faces[1].max == Approx(0.08));
  CHECK(c.max == Approx(0.12));
  CHECK(c.input_area == Approx(3.0));
  CHECK(c.area_ratio == Approx(0.9));
  CHECK(c.faces[2].area_share == Approx(1.5));
  const std::vector<FaceCoverage> worst = c.worst(2);
  REQUIRE(worst.size() == 2);
  CHECK(worst[0].face == 2);
  CHECK(worst[1].face == 1);
  CHECK(c.spearman_l2 == Approx(1));  // stretch and distance grow together
  CHECK(c.pearson_l2 > 0.9);
  CHECK(c.spearman_area == Approx(1));
  CHECK(c.face_max.max == Approx(0.12));

  CHECK(pearson_correlation({1, 2, 3}, {6, 4, 2}) == Approx(-1));
  CHECK(spearman_correlation({1, 2, 3, 4}, {1, 4, 9, 100}) == Approx(1));
  CHECK(pearson_correlation({1, 1, 1}, {1, 2, 3}) == 0);
}

TEST_CASE("point_distances: exact distances to a mesh", "[remesh][coverage]") {
  TriMesh square;
  square.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  square.triangles = {{0, 1, 2}, {0, 2, 3}};
  const std::vector<double> d =
      point_distances(square, {{0.5, 0.5, 2}, {0.25, 0.75, 0}, {2, 0.5, 0}, {4, 5, 0}});
  REQUIRE(d.size() == 4);
  CHECK(d[0] == Approx(2));
  CHECK(d[1] == Approx(0).margin(1e-12));
  CHECK(d[2] == Approx(1));
  CHECK(d[3] == Approx(5));
  CHECK(std::isinf(point_distances(TriMesh{}, {{0, 0, 0}})[0]));
}

TEST_CASE("icosphere remesh: charts near isometric, tiny one-sided distance, area kept",
          "[remesh][coverage]") {
  const TriMesh input = icosphere(4);
  auto domain = build_base_domain_for_any_mesh(input);
  REQUIRE(domain.is_ok());
  const BaseDomain& d = domain.value();
  const SurfaceLocator locator(d);
  auto h = SemiRegularHierarchy::build(static_cast<uint32_t>(d.base.positions.size()),
                                       d.base.triangles, 3);
  REQUIRE(h.is_ok());
  RemeshOptions options;
  options.geometric_levels = 2;
  auto r = remesh(d, locator, h.value(), identity_face_map(d.base.triangles.size()), options);
  REQUIRE(r.is_ok());
  const TriMesh finest = remesh_level(r.value(), h.value(), 3);
  const CoverageSamples samples = sample_charts(d.charts, 20000);
  const double diagonal = bounding_box(input.positions).diagonal();
  const RemeshCoverage c = remesh_coverage(
      d.charts, samples, point_distances(finest, samples.points), diagonal, surface_area(finest));
  WARN("icosphere(4) J=3: coverage max " << c.max << " rms " << c.rms << ", area ratio "
                                         << c.area_ratio << ", stretch L2 p50 " << c.stretch_l2.p50
                                         << " max " << c.stretch_l2.max);
  CHECK(c.faces.size() == d.base.triangles.size());
  CHECK(c.input_area == Approx(surface_area(input)).epsilon(1e-9));
  CHECK(c.max < 0.01);
  CHECK(c.rms < 0.002);
  CHECK(c.area_ratio > 0.97);
  CHECK(c.area_ratio < 1.0 + 1e-9);  // chords of a convex surface: never more area
  CHECK(c.stretch_l2.p50 < 1.15);
  CHECK(c.stretch_l2.max < 1.5);
}

}  // namespace semiwave
