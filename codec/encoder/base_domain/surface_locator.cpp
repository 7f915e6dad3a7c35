#include "codec/encoder/base_domain/surface_locator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace semiwave {
namespace {

int cell_of(double x, int resolution) {
  const int c = static_cast<int>(std::floor(x * resolution));
  return std::min(std::max(c, 0), resolution - 1);
}

// Barycentric coordinates of q in triangle (a, b, c); false for a degenerate triangle.
bool barycentric(Vec2 q, Vec2 a, Vec2 b, Vec2 c, double out[3]) {
  const double area = cross(b - a, c - a);
  if (!(area > 0) && !(area < 0)) return false;
  out[1] = cross(q - a, c - a) / area;
  out[2] = cross(b - a, q - a) / area;
  out[0] = 1.0 - out[1] - out[2];
  return true;
}

}  // namespace

SurfaceLocator::SurfaceLocator(const BaseDomain& domain) : charts_(domain.charts.data()) {
  grids_.resize(domain.charts.size());
  for (size_t f = 0; f < domain.charts.size(); ++f) {
    const Chart& chart = domain.charts[f];
    Grid& grid = grids_[f];
    const size_t n = chart.triangles.size();
    grid.resolution = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(n))));
    const int r = grid.resolution;
    std::vector<uint32_t> count(static_cast<size_t>(r) * r + 1, 0);
    auto for_cells = [&](const Triangle& t, auto&& visit) {
      double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
      for (int k = 0; k < 3; ++k) {
        const Vec2 q = chart.uv[t[k]];
        lo[0] = std::min(lo[0], q.x), hi[0] = std::max(hi[0], q.x);
        lo[1] = std::min(lo[1], q.y), hi[1] = std::max(hi[1], q.y);
      }
      // Pad by a hair so that points on a shared cell border find both triangles.
      const double pad = 1e-9;
      const int x0 = cell_of(lo[0] - pad, r), x1 = cell_of(hi[0] + pad, r);
      const int y0 = cell_of(lo[1] - pad, r), y1 = cell_of(hi[1] + pad, r);
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) visit(static_cast<size_t>(y) * r + x);
      }
    };
    for (const Triangle& t : chart.triangles) for_cells(t, [&](size_t c) { ++count[c + 1]; });
    for (size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
    grid.cell_start = count;
    grid.cell_triangles.resize(count.back());
    std::vector<uint32_t> fill(count.begin(), count.end() - 1);
    for (uint32_t i = 0; i < n; ++i) {
      for_cells(chart.triangles[i], [&](size_t c) { grid.cell_triangles[fill[c]++] = i; });
    }
  }
}

SurfaceLocator::Location SurfaceLocator::locate(const DomainPoint& p) const {
  const Chart& chart = charts_[p.face];
  const Grid& grid = grids_[p.face];
  double u = std::max(p.u, 0.0), v = std::max(p.v, 0.0);
  if (u + v > 1.0) {
    const double s = u + v;
    u /= s;
    v /= s;
  }
  const Vec2 q{u, v};
  const int r = grid.resolution;
  Location best;
  double best_min = -std::numeric_limits<double>::infinity();
  auto try_cell = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= r || y >= r) return;
    const size_t c = static_cast<size_t>(y) * r + x;
    for (uint32_t i = grid.cell_start[c]; i < grid.cell_start[c + 1]; ++i) {
      const uint32_t t = grid.cell_triangles[i];
      const Triangle& tri = chart.triangles[t];
      double b[3];
      if (!barycentric(q, chart.uv[tri[0]], chart.uv[tri[1]], chart.uv[tri[2]], b)) continue;
      const double m = std::min(b[0], std::min(b[1], b[2]));
      if (m > best_min) {
        best_min = m;
        best.triangle = t;
        std::copy(b, b + 3, best.bary);
      }
    }
  };
  const int cx = cell_of(u, r), cy = cell_of(v, r);
  try_cell(cx, cy);
  constexpr double kInside = -1e-12;
  if (best_min < kInside) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx != 0 || dy != 0) try_cell(cx + dx, cy + dy);
      }
    }
  }
  if (best_min < kInside) {
    for (int y = 0; y < r; ++y) {
      for (int x = 0; x < r; ++x) try_cell(x, y);
    }
  }
  // Clamp (rounding at borders) and renormalize.
  double sum = 0;
  for (double& b : best.bary) {
    b = std::max(b, 0.0);
    sum += b;
  }
  if (sum > 0) {
    for (double& b : best.bary) b /= sum;
  } else {
    best.bary[0] = 1, best.bary[1] = best.bary[2] = 0;
  }
  return best;
}

Vec3 SurfaceLocator::evaluate(const DomainPoint& p) const {
  const Location l = locate(p);
  const Chart& chart = charts_[p.face];
  const Triangle& t = chart.triangles[l.triangle];
  return l.bary[0] * chart.xyz[t[0]] + l.bary[1] * chart.xyz[t[1]] + l.bary[2] * chart.xyz[t[2]];
}

}  // namespace semiwave
