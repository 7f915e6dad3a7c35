#include "codec/encoder/base_domain/chart_stretch.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace semiwave {

ChartStretch chart_stretch(const Chart& chart, StretchDomain domain) {
  ChartStretch out;
  const double h = std::sqrt(3.0) / 2;
  auto to_domain = [&](Vec2 p) {
    return domain == StretchDomain::kEquilateral ? Vec2{p.x + 0.5 * p.y, h * p.y} : p;
  };
  double weighted = 0, linf_squared = 0;
  std::vector<std::pair<double, double>> gamma_squared;  // (Gamma^2, surface area) per triangle
  gamma_squared.reserve(chart.triangles.size());
  for (const Triangle& t : chart.triangles) {
    const Vec2 p0 = to_domain(chart.uv[t[0]]), p1 = to_domain(chart.uv[t[1]]),
               p2 = to_domain(chart.uv[t[2]]);
    const Vec3 &q0 = chart.xyz[t[0]], &q1 = chart.xyz[t[1]], &q2 = chart.xyz[t[2]];
    const double twice_domain = cross(p1 - p0, p2 - p0);
    const double area3 = 0.5 * norm(cross(q1 - q0, q2 - q0));
    out.domain_area += 0.5 * std::abs(twice_domain);
    out.surface_area += area3;
    if (!(std::abs(twice_domain) > 0) || !(area3 > 0)) continue;
    // Sander et al.'s S_s and S_t (signed domain area: the formula holds in either orientation).
    const Vec3 ss =
        (1.0 / twice_domain) * ((p1.y - p2.y) * q0 + (p2.y - p0.y) * q1 + (p0.y - p1.y) * q2);
    const Vec3 st =
        (1.0 / twice_domain) * ((p2.x - p1.x) * q0 + (p0.x - p2.x) * q1 + (p1.x - p0.x) * q2);
    const double a = dot(ss, ss), b = dot(ss, st), c = dot(st, st);
    const double root = std::sqrt((a - c) * (a - c) + 4 * b * b);
    weighted += 0.5 * (a + c) * area3;  // L2(T)^2 = (a + c) / 2
    linf_squared = std::max(linf_squared, 0.5 * (a + c + root));
    gamma_squared.emplace_back(0.5 * (a + c + root), area3);
  }
  if (!(out.surface_area > 0) || !(out.domain_area > 0) || !(weighted > 0)) return out;
  const double normalization = out.domain_area / out.surface_area;  // squared scale
  out.l2 = std::sqrt(weighted / out.surface_area * normalization);
  out.linf = std::sqrt(linf_squared * normalization);
  std::sort(gamma_squared.begin(), gamma_squared.end());
  double below = 0;
  for (const auto& [g2, area] : gamma_squared) {
    below += area;
    if (below >= 0.95 * out.surface_area) {
      out.linf_p95 = std::sqrt(g2 * normalization);
      break;
    }
  }
  return out;
}

}  // namespace semiwave
