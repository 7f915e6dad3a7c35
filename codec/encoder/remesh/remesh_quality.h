// Quality figures for a remesh: how evenly the samples are spread on the surface (triangle
// quality), how far each base chart's input surface lies from the remesh (coverage), and how
// much each chart's parameterization stretches (Sander et al. 2001).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "codec/common/tri_mesh.h"
#include "codec/common/vec3.h"
#include "codec/encoder/base_domain/base_domain.h"
#include "codec/encoder/base_domain/chart_stretch.h"

namespace semiwave {

struct TriangleQuality {
  double min_angle_p05_degrees = 0;  // 5th percentile of the per-triangle minimum angle
  double min_angle_degrees = 0;      // smallest angle of the mesh
  double edge_length_cv = 0;         // coefficient of variation (stddev / mean) of edge lengths
};

// Precondition: every triangle references valid positions. Each undirected edge of a
// triangle is counted once per triangle side (interior edges twice): the CV is unaffected.
TriangleQuality triangle_quality(const TriMesh& mesh);

// ---- Coverage ------------------------------------------------------------------------------
//
// The one-sided distance from the input to a remesh, restricted to what maps into each base
// face: every chart is sampled (its vertices, plus area-uniform random points shared among the
// charts by surface area), each sample's distance to the remesh is measured by the caller
// (point_distances in codec/encoder/metric/surface_distance.h, against the whole remesh), and
// remesh_coverage aggregates per base face.

struct CoverageSamples {
  std::vector<Vec3> points;
  std::vector<uint32_t> face;  // base face (chart) of each point
  std::vector<char> random;    // 1: area-uniform sample (enters RMS and max); 0: chart vertex
                               // (enters the max only)
};

// `random_samples` area-uniform points over all charts together (each chart gets its share in
// expectation) after every chart vertex. Deterministic for a seed.
CoverageSamples sample_charts(const std::vector<Chart>& charts, size_t random_samples,
                              uint64_t seed = 1);

struct FaceCoverage {
  uint32_t face = 0;
  double max = 0, rms = 0;  // one-sided distance input -> remesh, relative to the diagonal
  ChartStretch stretch;     // chart_stretch (kEquilateral)
  double area_share = 0;    // chart's surface area / (input area / base faces): 1 = average
  Vec3 worst_point;         // the chart's sample farthest from the remesh
};

struct Quantiles {
  double p50 = 0, p90 = 0, p99 = 0, max = 0;
};

struct RemeshCoverage {
  std::vector<FaceCoverage> faces;  // one per base face, in base-face order
  double max = 0, rms = 0;          // over every sample (one-sided input -> remesh)
  Quantiles face_max, face_rms, stretch_l2, stretch_linf, stretch_linf_p95,
      area_share;  // over base faces
  // Over base faces, between the chart's stretch (or area share) and its max distance: Pearson
  // (linear) and Spearman (rank) correlation coefficients; 0 when either side is constant.
  double pearson_l2 = 0, spearman_l2 = 0, pearson_linf = 0, spearman_linf = 0;
  double pearson_linf_p95 = 0, spearman_linf_p95 = 0;
  double pearson_area = 0, spearman_area = 0;
  double input_area = 0, remesh_area = 0, area_ratio = 0;  // remesh / input
  size_t samples = 0;
  // Faces by decreasing max distance (the first `count`).
  std::vector<FaceCoverage> worst(size_t count) const;
};

// Preconditions: distances[i] is the absolute distance of samples.points[i] to the remesh;
// samples.face[i] < charts.size(); diagonal > 0 (the input's bbox diagonal).
RemeshCoverage remesh_coverage(const std::vector<Chart>& charts, const CoverageSamples& samples,
                               const std::vector<double>& distances, double diagonal,
                               double remesh_area);

// Pearson's and Spearman's correlation coefficients of two equally long series (0 when either is
// constant or shorter than 2). Spearman's uses average ranks for ties.
double pearson_correlation(const std::vector<double>& x, const std::vector<double>& y);
double spearman_correlation(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace semiwave
