// How much a base face's chart stretches the surface, for the remesh's coverage report and the
// base domain's fidelity rounds.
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
#pragma once

#include "codec/encoder/base_domain/base_domain.h"

namespace semiwave {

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

}  // namespace semiwave
