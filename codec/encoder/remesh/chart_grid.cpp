#include "codec/encoder/remesh/chart_grid.h"

#include <algorithm>
#include <cmath>

namespace semiwave {
namespace {

Vec3 interpolate_in_triangle(const Chart& chart, uint32_t t, Vec2 p) {
  const Triangle& tri = chart.triangles[t];
  const Vec2 a = chart.uv[tri[0]], b = chart.uv[tri[1]], c = chart.uv[tri[2]];
  const double area = cross(b - a, c - a);
  double wb = cross(p - a, c - a) / area;
  double wc = cross(b - a, p - a) / area;
  // Clamp: p is inside up to rounding; keep the weights a convex combination.
  wb = std::clamp(wb, 0.0, 1.0);
  wc = std::clamp(wc, 0.0, 1.0 - wb);
  const double wa = 1.0 - wb - wc;
  return wa * chart.xyz[tri[0]] + wb * chart.xyz[tri[1]] + wc * chart.xyz[tri[2]];
}

}  // namespace

ChartGrid::ChartGrid(const Chart& chart) : chart_(&chart) {
  const size_t n = chart.triangles.size();
  resolution_ = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(n) / 2.0)), 1, 512);
  const size_t cells = static_cast<size_t>(resolution_) * resolution_;
  std::vector<uint32_t> counts(cells + 1, 0);
  auto for_cells = [&](uint32_t t, auto&& f) {
    const Triangle& tri = chart.triangles[t];
    double x0 = chart.uv[tri[0]].x, x1 = x0, y0 = chart.uv[tri[0]].y, y1 = y0;
    for (int k = 1; k < 3; ++k) {
      x0 = std::min(x0, chart.uv[tri[k]].x);
      x1 = std::max(x1, chart.uv[tri[k]].x);
      y0 = std::min(y0, chart.uv[tri[k]].y);
      y1 = std::max(y1, chart.uv[tri[k]].y);
    }
    for (int y = cell(y0); y <= cell(y1); ++y) {
      for (int x = cell(x0); x <= cell(x1); ++x) f(static_cast<size_t>(y) * resolution_ + x);
    }
  };
  for (uint32_t t = 0; t < n; ++t) for_cells(t, [&](size_t c) { ++counts[c + 1]; });
  for (size_t c = 0; c < cells; ++c) counts[c + 1] += counts[c];
  cell_start_ = counts;
  cell_triangles_.resize(counts[cells]);
  for (uint32_t t = 0; t < n; ++t)
    for_cells(t, [&](size_t c) { cell_triangles_[counts[c]++] = t; });
}

int ChartGrid::cell(double x) const {
  // Pad by a rounding margin so points on a cell border see both cells' triangles.
  const int c = static_cast<int>(std::floor(x * resolution_));
  return std::clamp(c, 0, resolution_ - 1);
}

Vec3 locate_in_chart(const ChartGrid& grid, Vec2 p) {
  const Chart& chart = grid.chart();
  uint32_t best = UINT32_MAX;
  double best_score = -HUGE_VAL;
  grid.for_candidates(p, p, [&](uint32_t t) {
    const Triangle& tri = chart.triangles[t];
    const Vec2 a = chart.uv[tri[0]], b = chart.uv[tri[1]], c = chart.uv[tri[2]];
    const double area = cross(b - a, c - a);
    if (!(area > 0)) return;
    const double wb = cross(p - a, c - a) / area, wc = cross(b - a, p - a) / area;
    const double score = std::min({1.0 - wb - wc, wb, wc});  // >= 0 inside
    if (score > best_score) {
      best_score = score;
      best = t;
    }
  });
  if (best == UINT32_MAX) {  // p off the grid's cells' triangles: search everything
    for (uint32_t t = 0; t < chart.triangles.size(); ++t) {
      const Triangle& tri = chart.triangles[t];
      const Vec2 a = chart.uv[tri[0]], b = chart.uv[tri[1]], c = chart.uv[tri[2]];
      const double area = cross(b - a, c - a);
      if (!(area > 0)) continue;
      const double wb = cross(p - a, c - a) / area, wc = cross(b - a, p - a) / area;
      const double score = std::min({1.0 - wb - wc, wb, wc});
      if (score > best_score) {
        best_score = score;
        best = t;
      }
    }
  }
  if (best == UINT32_MAX) return chart.xyz.empty() ? Vec3{} : chart.xyz.front();
  return interpolate_in_triangle(chart, best, p);
}

}  // namespace semiwave
