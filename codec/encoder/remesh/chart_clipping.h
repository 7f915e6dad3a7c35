// The part of a chart inside a triangle of its parameter plane, as a chart of its own: the
// overlay that geometric resampling needs to re-parameterize each sub-triangle on its own.
#pragma once

#include <array>

#include "codec/common/vec3.h"
#include "codec/encoder/base_domain/base_domain.h"
#include "codec/encoder/remesh/chart_grid.h"

namespace semiwave {

// Clips the triangles of grid.chart() to the ccw triangle `region` (in the chart's uv) and
// returns the pieces as one planar triangulation: uv stays in the chart's plane, xyz is the
// surface point (exactly on the input surface: pieces are affine images of chart triangles).
// Pieces that share a crossing share its vertex (vertices are keyed by how they arise: a chart
// vertex, the crossing of a chart edge with a side of `region`, or a corner of `region`), so
// the result is a disc when `region` lies inside the chart. Chart vertices within a rounding
// margin of a side count as on it, so no sliver is cut off. Polygons with collinear corners get
// a centre vertex instead of a fan, so no triangle is degenerate.
Chart clip_chart(const ChartGrid& grid, const std::array<Vec2, 3>& region);

}  // namespace semiwave
