// Point location inside one chart (a planar triangulation with surface positions), for the
// geometric resampling's own region maps.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/common/vec3.h"
#include "codec/encoder/base_domain/base_domain.h"

namespace semiwave {

// A uniform grid over one chart's uv triangles, for "which triangles may a segment cross".
class ChartGrid {
 public:
  // Precondition: chart is a planar triangulation of the canonical triangle (uv in [0,1]^2).
  explicit ChartGrid(const Chart& chart);

  // Calls visit(t) for every chart triangle whose uv box meets the box of segment a-b
  // (possibly more than once for a triangle spanning several cells: callers must dedupe).
  template <typename Visit>
  void for_candidates(Vec2 a, Vec2 b, Visit&& visit) const;

  const Chart& chart() const { return *chart_; }

 private:
  int cell(double x) const;
  const Chart* chart_;
  int resolution_ = 1;
  std::vector<uint32_t> cell_start_;  // CSR over cells
  std::vector<uint32_t> cell_triangles_;
};

// The surface point at chart position p (clamped into the chart: the nearest triangle when p
// falls in none by rounding). Cost: the triangles in p's grid cell.
Vec3 locate_in_chart(const ChartGrid& grid, Vec2 p);

template <typename Visit>
void ChartGrid::for_candidates(Vec2 a, Vec2 b, Visit&& visit) const {
  const int x0 = cell(std::min(a.x, b.x)), x1 = cell(std::max(a.x, b.x));
  const int y0 = cell(std::min(a.y, b.y)), y1 = cell(std::max(a.y, b.y));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const size_t c = static_cast<size_t>(y) * resolution_ + x;
      for (uint32_t i = cell_start_[c]; i < cell_start_[c + 1]; ++i) visit(cell_triangles_[i]);
    }
  }
}

}  // namespace semiwave
