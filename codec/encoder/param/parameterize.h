// Fixed-boundary parameterization of a disc-topology triangle patch (Tutte 1963, Floater 1997).
//
// Every interior vertex is placed at a weighted combination of its neighbours; the boundary is
// fixed (usually on a convex polygon). With positive weights and a convex boundary the map is a
// bijection, so a flipped triangle from kShapePreserving, kMeanValue or kUniform is a bug.
// kHarmonic (cotangent weights, Eck et al. 1995) may have negative weights and may flip.
// Caveat of the guarantee (Floater 2003): an interior edge joining two boundary vertices that land
// on the same straight side of the polygon makes its triangle(s) collinear (zero area, counted as
// flipped by measure_distortion). A circle never has this; for polygons, put a corner at such a
// vertex or cut the edge away (cut_geodesic_disc does: geodesic_disc.h).
//
// Systems: kShapePreserving and kMeanValue give unsymmetric rows (I - Lambda_II) u_I =
// Lambda_IB u_B; kHarmonic and kUniform are assembled as the symmetric Laplacian
// L_II u_I = -L_IB u_B (same solution as the normalized rows), so conjugate gradients apply.
// The u and v right-hand sides share one matrix (and one preconditioner / factorization).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "codec/common/halfedge.h"
#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"
#include "codec/common/vec3.h"

namespace semiwave::param {

enum class Weights { kShapePreserving, kMeanValue, kHarmonic, kUniform };
enum class Solver { kBiCgStab, kConjugateGradient, kDirect };
// Preconditioner of the iterative solvers: incomplete LU with threshold (Bi-CGSTAB) or incomplete
// Cholesky (CG), or Jacobi (diagonal). kAutomatic, picked by measurement (semiwave bench-param on
// bunny00 discs, CPU time): ILUT for Bi-CGSTAB (1.4-2x faster than Jacobi from 5,000 vertices
// on, 0.8x below 2,000), Jacobi for CG (Eigen's incomplete Cholesky is 1.3x slower at every size).
enum class Preconditioner { kAutomatic, kIncomplete, kDiagonal };

struct FixedBoundary {             // every boundary vertex of the patch with its planar position
  std::vector<uint32_t> vertices;  // (a convex polygon gives the bijectivity guarantee)
  std::vector<Vec2> uv;
};

struct ParamOptions {
  Weights weights = Weights::kShapePreserving;
  Solver solver = Solver::kBiCgStab;
  double tolerance = 1e-10;  // relative residual |Ax - b| / |b| of the iterative solvers
  int max_iterations = 10000;
  const std::vector<Vec2>* warm_start = nullptr;  // uv of every vertex, initial guess (iterative)
  Preconditioner preconditioner = Preconditioner::kAutomatic;
};

struct ParamResult {
  std::vector<Vec2> uv;  // every vertex, input order; fixed vertices exactly at their given uv
  int iterations = 0;    // max over the u and v solves; 0 for the direct solver
  double residual = 0;   // true relative residual |Ax - b| / |b| over both right-hand sides
  double seconds = 0;    // whole call (wall clock): validation, weights, assembly, solve
  // Extensions (compatible with the pinned contract):
  double solve_seconds = 0;      // preconditioner/factorization + solve only (wall clock)
  size_t fallback_vertices = 0;  // interior vertices whose fan was too degenerate for the chosen
                                 // convex weights (see weights.h for the fallback chain)
  size_t unknowns = 0;           // interior (free) vertices
};

// Disc patch (one boundary loop, every boundary vertex in `fixed`); uv for every vertex, input
// order. Every vertex must belong to a triangle. `fixed` may also pin interior vertices.
// Errors: kInvalidMesh when the patch is not a disc (the message says what it is instead:
// "2 boundary loops", "closed surface (genus 1)", "3 connected components", ...) or is not an
// oriented manifold; kInvalidArgument for an incomplete/duplicated/out-of-range `fixed`, a
// non-finite position, a warm start of the wrong size, or CG on an unsymmetric system;
// kLimitExceeded when an iterative solver does not converge in max_iterations;
// kInternal when a solver breaks down numerically.
Result<ParamResult> parameterize(const std::vector<Vec3>& positions,
                                 const std::vector<Triangle>& triangles, const FixedBoundary& fixed,
                                 const ParamOptions& options = {});
// The same with the patch's adjacency given (built from `triangles`, e.g. by
// HalfedgeConnectivity::from_twins), for callers that map one patch several times.
Result<ParamResult> parameterize(const std::vector<Vec3>& positions,
                                 const HalfedgeConnectivity& adjacency, const FixedBoundary& fixed,
                                 const ParamOptions& options = {});

// Boundary maps: `loop` = ordered boundary vertices (ccw as HalfedgeConnectivity::boundary_loops
// gives for a ccw-oriented patch). Polygon: corners[i] = index into loop pinned to polygon[i]
// (convex, ccw), the vertices between two corners spaced by chord length along that side.
// Preconditions: corners strictly increasing modulo the loop (cyclic order), polygon.size() ==
// corners.size() >= 3. Zero-length chords are spread evenly so no two vertices coincide.
FixedBoundary map_boundary_to_polygon(const std::vector<Vec3>& positions,
                                      const std::vector<uint32_t>& loop,
                                      const std::vector<size_t>& corners,
                                      const std::vector<Vec2>& polygon);
// Unit circle centred at the origin, loop[0] at angle 0, chord-length spacing.
FixedBoundary map_boundary_to_circle(const std::vector<Vec3>& positions,
                                     const std::vector<uint32_t>& loop);

const char* weights_name(Weights weights);  // "shape-preserving", "mean-value", ...
const char* solver_name(Solver solver);     // "bicgstab", "cg", "direct"

}  // namespace semiwave::param
