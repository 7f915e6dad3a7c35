// SurfaceLocator on a hand-made chart: a triangulated canonical triangle carrying a curved
// surface, so that exact values are known at vertices and along edges.
#include "codec/encoder/base_domain/surface_locator.h"

#include <catch2/catch.hpp>
#include <random>

namespace semiwave {
namespace {

Vec3 surface(double u, double v) { return {u, v, 0.3 * u * v + 0.1 * u * u}; }

// One base face whose chart is the regular n-subdivision of the canonical triangle.
BaseDomain one_chart_domain(int n) {
  BaseDomain domain;
  domain.base.positions = {surface(0, 0), surface(1, 0), surface(0, 1)};
  domain.base.triangles = {{0, 1, 2}};
  Chart chart;
  auto index = [n](int i, int j) {  // i along u, j along v, i + j <= n
    return static_cast<uint32_t>(j * (n + 1) - j * (j - 1) / 2 + i);
  };
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i + j <= n; ++i) {
      const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
      chart.uv.push_back({u, v});
      chart.xyz.push_back(surface(u, v));
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i + j < n; ++i) {
      chart.triangles.push_back({index(i, j), index(i + 1, j), index(i, j + 1)});
      if (i + j + 1 < n) {
        chart.triangles.push_back({index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)});
      }
    }
  }
  domain.charts.push_back(chart);
  return domain;
}

TEST_CASE("locator reproduces chart vertices, edges and clamps outside points",
          "[base_domain][locator]") {
  const BaseDomain domain = one_chart_domain(9);
  const SurfaceLocator locator(domain);
  const Chart& chart = domain.charts[0];
  for (size_t i = 0; i < chart.uv.size(); ++i) {
    const Vec3 p = locator.evaluate({0, chart.uv[i].x, chart.uv[i].y});
    REQUIRE(distance(p, chart.xyz[i]) < 1e-14);
  }
  // Midpoints of chart edges interpolate their ends.
  for (const Triangle& t : chart.triangles) {
    for (int k = 0; k < 3; ++k) {
      const Vec2 a = chart.uv[t[k]], b = chart.uv[t[(k + 1) % 3]];
      const Vec3 expect = 0.5 * (chart.xyz[t[k]] + chart.xyz[t[(k + 1) % 3]]);
      REQUIRE(distance(locator.evaluate({0, 0.5 * (a.x + b.x), 0.5 * (a.y + b.y)}), expect) <
              1e-14);
    }
  }
  // Outside points clamp onto the triangle.
  REQUIRE(distance(locator.evaluate({0, -0.5, -0.1}), surface(0, 0)) < 1e-14);
  REQUIRE(distance(locator.evaluate({0, 2.0, 2.0}), locator.evaluate({0, 0.5, 0.5})) < 1e-14);
  REQUIRE(distance(locator.evaluate({0, 1.0 + 1e-13, 0}), surface(1, 0)) < 1e-12);
  // Random interior points: the result lies in the plane of the located triangle and has the
  // query's (u, v) as its x, y (the surface is a graph over (u, v)).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int i = 0; i < 2000; ++i) {
    double u = unit(rng), v = unit(rng);
    if (u + v > 1) u = 1 - u, v = 1 - v;
    const Vec3 p = locator.evaluate({0, u, v});
    REQUIRE(p.x == Approx(u).margin(1e-14));
    REQUIRE(p.y == Approx(v).margin(1e-14));
    const SurfaceLocator::Location l = locator.locate({0, u, v});
    REQUIRE(l.bary[0] >= 0);
    REQUIRE(l.bary[1] >= 0);
    REQUIRE(l.bary[2] >= 0);
  }
}

TEST_CASE("locator keeps working after its domain is moved", "[base_domain][locator]") {
  BaseDomain domain = one_chart_domain(5);
  const SurfaceLocator locator(domain);
  const BaseDomain moved = std::move(domain);
  REQUIRE(distance(locator.evaluate({0, 0.2, 0.6}), surface(0.2, 0.6)) < 0.05);
  REQUIRE(distance(locator.evaluate({0, 1, 0}), moved.charts[0].xyz[5]) < 1e-14);
}

}  // namespace
}  // namespace semiwave
