// Triangle-quality figures for a remesh: how evenly the samples are spread on the surface.
#pragma once

#include "codec/common/tri_mesh.h"

namespace semiwave {

struct TriangleQuality {
  double min_angle_p05_degrees = 0;  // 5th percentile of the per-triangle minimum angle
  double min_angle_degrees = 0;      // smallest angle of the mesh
  double edge_length_cv = 0;         // coefficient of variation (stddev / mean) of edge lengths
};

// Precondition: every triangle references valid positions. Each undirected edge of a
// triangle is counted once per triangle side (interior edges twice): the CV is unaffected.
TriangleQuality triangle_quality(const TriMesh& mesh);

}  // namespace semiwave
