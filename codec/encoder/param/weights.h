// Per-vertex weights of the fixed-boundary parameterization, one algorithm per .cpp file.
//
// Each function takes an interior vertex (`center`) and its neighbours in counter-clockwise
// order (`ring`, a closed fan: ring[k], ring[k+1] and center form a triangle, indices mod d) and
// writes one weight per neighbour into `weights` (resized to ring.size()).
//
// Convex weights (shape-preserving, mean-value, uniform) are positive and sum to one; they return
// false when the fan is too degenerate for their formula (zero-length edge, zero total angle, the
// centre outside the polar map's neighbour polygon) and leave `weights` unspecified.
// convex_weights() applies the fallback chain shape-preserving -> mean-value -> uniform, so every
// fan, however degenerate, gets positive, finite weights summing to one and no NaN ever reaches
// the linear system.
#pragma once

#include <vector>

#include "codec/common/vec3.h"
#include "codec/encoder/param/parameterize.h"

namespace semiwave::param {

// Floater 1997: local geodesic polar map (edge lengths kept, angles scaled to sum to 2*pi); for
// each neighbour l, barycentric coordinates of the centre in the triangle (p_l, p_r, p_r+1) the
// ray from p_l through the centre leaves through; lambda = average over l. Linear precision.
// A centre on a segment (p_l, p_r) (two candidate triangles) is handled by taking the candidate
// with the largest minimum barycentric coordinate: both give the same coordinates.
bool shape_preserving_weights(const Vec3& center, const std::vector<Vec3>& ring,
                              std::vector<double>* weights);

// Floater 2003: w_j = (tan(a_{j-1}/2) + tan(a_j/2)) / |x_j - x_i|, normalized. Linear precision.
bool mean_value_weights(const Vec3& center, const std::vector<Vec3>& ring,
                        std::vector<double>* weights);

// Tutte 1963: 1/d each. Never fails.
bool uniform_weights(const Vec3& center, const std::vector<Vec3>& ring,
                     std::vector<double>* weights);

// Cotangent weights w_j = cot(alpha_j) + cot(beta_j) (angles opposite edge (center, ring[j])),
// NOT normalized: symmetric between two interior vertices (bit-exactly: both sides evaluate the
// same expressions), may be negative on obtuse triangles. Degenerate triangles: a zero-length
// edge contributes 0, and each cotangent is clamped to [-kMaxCotangent, kMaxCotangent] so a
// zero angle cannot produce infinity. Always returns true.
constexpr double kMaxCotangent = 1e4;
bool cotangent_weights(const Vec3& center, const std::vector<Vec3>& ring,
                       std::vector<double>* weights);

// The convex weights of `method` (kShapePreserving, kMeanValue or kUniform) with the fallback
// chain above. Returns true if `method` itself succeeded, false if a fallback was used.
bool convex_weights(Weights method, const Vec3& center, const std::vector<Vec3>& ring,
                    std::vector<double>* weights);

}  // namespace semiwave::param
