// Metro-style distance between two triangle surfaces (Cignoni, Rocchini, Scopigno 1998).
//
// Each surface is sampled area-uniformly (`samples` random points, plus all of its vertices)
// and every sample's exact distance to the nearest triangle of the other surface is taken
// (an AABB tree answers the queries). One-sided values in both directions, then
//   rms       = max(rms_ab, rms_ba)   (symmetric RMS)
//   hausdorff = max(max_ab, max_ba)   (symmetric Hausdorff)
// where "ab" means samples on `reference` measured against `test`, "ba" the converse.
// Every distance is divided by the REFERENCE's bounding-box diagonal, so the numbers are
// comparable across meshes; psnr = 20 log10(diagonal / absolute rms) = -20 log10(rms).
//
// Contract:
// - RMS is taken over the area-uniform random samples only (vertices would bias it towards
//   densely tessellated regions); the maxima also include every vertex, so a lone stray vertex
//   is never missed by the Hausdorff value. With samples = 0 the RMS is over the vertices.
// - Cost (bunny00, 37.7k vertices, one core): ~0.26 s fixed (two AABB trees, vertex queries)
//   plus ~2 us per sample. 50k samples keep PSNR within +-0.03 dB across seeds; see
//   `semiwave bench --metric`.
// - Per-sample distances below 1e-12 of the diagonal are floating-point rounding of the sample
//   construction and count as zero.
// - Identical surfaces give rms = hausdorff = 0 and psnr = +infinity (no cap: callers that plot
//   or serialise must handle infinity).
// - If either mesh has no triangle of positive area, or the reference's diagonal is zero, every
//   distance is +infinity and psnr is -infinity: the test says nothing about the reference.
// - Deterministic: the same meshes, options and seed give bit-identical results on one
//   platform (own uniform-double construction from std::mt19937_64, no std distributions).
// - Triangles may be in any orientation; non-manifold input and degenerate triangles are fine
//   (zero-area triangles receive no random samples but still count as nearest candidates).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "codec/common/tri_mesh.h"

namespace semiwave {

struct DistanceOptions {
  size_t samples = 200000;  // random area-uniform samples on EACH surface (vertices come on top)
  uint64_t seed = 1;
};

struct SurfaceDistance {
  double rms = 0, hausdorff = 0;  // symmetric, relative to the reference's bbox diagonal
  double rms_ab = 0, rms_ba = 0, max_ab = 0, max_ba = 0;
  double psnr = 0;  // dB; +inf for identical surfaces
};

SurfaceDistance surface_distance(const TriMesh& reference, const TriMesh& test,
                                 const DistanceOptions& options = {});

// The reference side prepared once (its AABB tree, its samples) for many comparisons against
// the same reference: `measure(test)` returns exactly what surface_distance(reference, test,
// options) returns. The reference mesh is copied; the object is immutable after construction.
class SurfaceDistanceReference {
 public:
  SurfaceDistanceReference(const TriMesh& reference, const DistanceOptions& options = {});
  ~SurfaceDistanceReference();
  SurfaceDistanceReference(SurfaceDistanceReference&&) noexcept;
  SurfaceDistanceReference& operator=(SurfaceDistanceReference&&) noexcept;

  SurfaceDistance measure(const TriMesh& test) const;

 private:
  struct Impl;  // keeps CGAL out of this header
  std::unique_ptr<Impl> impl_;
};

// The distance (absolute units, not divided by any diagonal) from each of `points` to the
// nearest triangle of `mesh`, through the same AABB tree as above; every value is +infinity when
// the mesh has no triangle of positive area. Cost: ~2 us per point plus the tree (~0.1 s per
// 100k triangles).
std::vector<double> point_distances(const TriMesh& mesh, const std::vector<Vec3>& points);

// `count` area-uniform random points on `mesh` (the samples surface_distance draws on the
// reference for the same seed), grouped by triangle; none when the mesh has no triangle of
// positive area. Triangles with an index out of range or a non-finite corner are skipped.
// Deterministic, as above.
std::vector<Vec3> area_uniform_samples(const TriMesh& mesh, size_t count, uint64_t seed);

}  // namespace semiwave
