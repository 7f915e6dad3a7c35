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

namespace semiwave {

struct TriangleQuality {
  double min_angle_p05_degrees = 0;  // 5th percentile of the per-triangle minimum angle
  double min_angle_degrees = 0;      // smallest angle of the mesh
  double edge_length_cv = 0;         // coefficient of variation (stddev / mean) of edge lengths
};

// Precondition: every triangle references valid positions. Each undirected edge of a
// triangle is counted once per triangle side (interior edges twice): the CV is unaffected.
TriangleQuality triangle_quality(const TriMesh& mesh);

// ---- Chart stretch -------------------------------------------------------------------------
//
// Sander, Snyder, Gortler, Hoppe, "Texture mapping progressive meshes" (SIGGRAPH 2001): for the
// affine map S of one chart triangle from its domain (s, t) to the surface, with Jacobian
// columns S_s, S_t and a = S_s.S_s, b = S_s.S_t, c = S_t.S_t, the singular values are
//   Gamma = sqrt((a + c + sqrt((a - c)^2 + 4 b^2)) / 2)   (largest stretch)
//   gamma = sqrt((a + c - sqrt((a - c)^2 + 4 b^2)) / 2)   (smallest)
// and L2(T) = sqrt((Gamma^2 + gamma^2) / 2), Linf(T) = Gamma. Over the chart,
//   L2   = sqrt(sum L2(T)^2 A3(T) / sum A3(T))   (A3: the triangle's surface area)
//   Linf = max over triangles of Linf(T) (triangles of zero domain or surface area skipped).
// Normalization: both are multiplied by sqrt(domain area / surface area) of the whole chart,
// i.e. measured as if the domain were scaled to the chart's surface area (Sander's own
// normalization). Then L2 >= 1 and Linf >= 1, with equality exactly for an isometric map
// (which is then area-proportional); the size of the chart does not enter (see area_share).
//
// The domain: kEquilateral (default) measures from the canonical triangle mapped affinely onto
// an equilateral triangle, the shape on which the semi-regular grid is regular (so a flat
// equilateral base face sampled at its dyadic points scores 1 and Linf bounds how much longer
// the longest remesh edge is than in an ideal chart); kCanonical measures from the chart's uv
// as stored (corners (0,0), (1,0), (0,1): a flat equilateral face then scores L2 ~ 1.07,
// Linf ~ 1.32, the right isoceles triangle's anisotropy).
enum class StretchDomain { kEquilateral, kCanonical };

struct ChartStretch {
  double l2 = 1, linf = 1;  // normalized as above: 1 = isometric
  // Linf is one triangle's: a sliver of the overlay can dominate it. linf_p95: the
  // surface-area-weighted 95th percentile of Gamma (normalized likewise), the robust version.
  double linf_p95 = 1;
  double surface_area = 0;  // sum of the chart triangles' areas in xyz
  double domain_area = 0;   // ... in the (possibly equilateral-mapped) domain
};

// Precondition: chart.uv and chart.xyz have one entry per chart vertex. A chart with no surface
// or domain area scores l2 = linf = 1.
ChartStretch chart_stretch(const Chart& chart, StretchDomain domain = StretchDomain::kEquilateral);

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
