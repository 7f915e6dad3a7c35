#include "codec/encoder/remesh/chart_segments.h"

#include <algorithm>
#include <cmath>

namespace semiwave {
namespace {

// One piece of the curve: the segment's parameter interval inside one chart triangle and the
// surface points at its ends (the map is affine inside a triangle, so the piece is straight).
struct Piece {
  double t0, t1;
  Vec3 x0, x1;
};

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

// The pieces of the curve over segment a-b, sorted along the segment, overlaps removed.
std::vector<Piece> curve_pieces(const ChartGrid& grid, Vec2 a, Vec2 b) {
  const Chart& chart = grid.chart();
  const Vec2 d = b - a;
  const double scale = std::max(norm(d), 1e-300);
  std::vector<uint32_t> candidates;
  grid.for_candidates(a, b, [&](uint32_t t) { candidates.push_back(t); });
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());

  std::vector<Piece> pieces;
  for (uint32_t t : candidates) {
    const Triangle& tri = chart.triangles[t];
    double lo = 0.0, hi = 1.0;
    bool empty = false;
    for (int k = 0; k < 3 && !empty; ++k) {
      const Vec2 p = chart.uv[tri[k]], q = chart.uv[tri[(k + 1) % 3]];
      const Vec2 e = q - p;
      // Inside the ccw triangle: cross(e, s(t) - p) >= 0, i.e. c0 + c1 t >= -tol.
      const double c0 = cross(e, a - p);
      const double c1 = cross(e, d);
      const double tol = 1e-12 * norm(e) * scale;
      if (std::abs(c1) <= 1e-300) {
        if (c0 < -tol) empty = true;
      } else if (c1 > 0) {
        lo = std::max(lo, (-tol - c0) / c1);
      } else {
        hi = std::min(hi, (-tol - c0) / c1);
      }
      if (lo >= hi) empty = true;
    }
    if (empty) continue;
    pieces.push_back({lo, hi, interpolate_in_triangle(chart, t, a + lo * d),
                      interpolate_in_triangle(chart, t, a + hi * d)});
  }
  std::sort(pieces.begin(), pieces.end(),
            [](const Piece& p, const Piece& q) { return p.t0 < q.t0 || (p.t0 == q.t0 && p.t1 > q.t1); });
  // Neighbouring triangles overlap on their shared edge (and a segment along an edge lies in
  // both): keep each stretch of the segment once.
  std::vector<Piece> kept;
  double covered = -1.0;
  for (Piece p : pieces) {
    if (p.t1 <= covered) continue;
    if (p.t0 < covered) {
      const double s = (covered - p.t0) / (p.t1 - p.t0);
      p.x0 = (1.0 - s) * p.x0 + s * p.x1;
      p.t0 = covered;
    }
    kept.push_back(p);
    covered = p.t1;
  }
  return kept;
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
  for (uint32_t t = 0; t < n; ++t) for_cells(t, [&](size_t c) { cell_triangles_[counts[c]++] = t; });
}

int ChartGrid::cell(double x) const {
  // Pad by a rounding margin so points on a cell border see both cells' triangles.
  const int c = static_cast<int>(std::floor(x * resolution_));
  return std::clamp(c, 0, resolution_ - 1);
}

double surface_curve_length(const ChartGrid& grid, Vec2 a, Vec2 b) {
  double length = 0.0;
  for (const Piece& p : curve_pieces(grid, a, b)) length += distance(p.x0, p.x1);
  return length;
}

std::optional<SurfaceCurvePoint> arclength_midpoint(const ChartGrid& grid, Vec2 a, Vec2 b) {
  const std::vector<Piece> pieces = curve_pieces(grid, a, b);
  double total = 0.0;
  for (const Piece& p : pieces) total += distance(p.x0, p.x1);
  const Vec2 d = b - a;
  if (pieces.empty()) return std::nullopt;
  double remaining = 0.5 * total;
  for (const Piece& p : pieces) {
    const double len = distance(p.x0, p.x1);
    if (remaining <= len && len > 0.0) {
      const double s = remaining / len;
      const double t = p.t0 + s * (p.t1 - p.t0);
      return SurfaceCurvePoint{a + t * d, (1.0 - s) * p.x0 + s * p.x1};
    }
    remaining -= len;
  }
  const Piece& last = pieces.back();
  return SurfaceCurvePoint{a + last.t1 * d, last.x1};
}

}  // namespace semiwave
