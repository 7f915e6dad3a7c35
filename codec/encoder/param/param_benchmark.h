// The parameterization benchmark behind `semiwave bench-param` (the seed paper's Figure 2):
// time against patch size for several weight / solver / preconditioner combinations, measured
// side by side (repetitions interleaved across the combinations) on the same patches.
#pragma once

#include <string>
#include <vector>

#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"
#include "codec/encoder/param/boundary_map.h"
#include "codec/encoder/param/parameterize.h"

namespace semiwave::param {

struct BenchCase {
  Weights weights = Weights::kShapePreserving;
  Solver solver = Solver::kBiCgStab;
  Preconditioner preconditioner = Preconditioner::kAutomatic;  // as ParamOptions
};

// "ilut", "jacobi", "ic", "lu", "ldlt": the preconditioner or factorization actually used.
std::string preconditioner_label(const BenchCase& c);
// "shape-preserving/bicgstab-ilut", ...
std::string bench_case_label(const BenchCase& c);

// Figure 2's four (shape-preserving + Bi-CGSTAB, harmonic + CG, both with the direct solver)
// plus the controls that separate the effect of the weights from that of the solver: both
// weights with both solvers' preconditioners, harmonic with Bi-CGSTAB, mean-value, uniform.
std::vector<BenchCase> default_bench_cases();

struct BenchPatch {
  std::string name;
  TriMesh mesh;  // a disc
};

// Geodesic discs of the given sizes around `center` (see geodesic_disc.h).
Result<std::vector<BenchPatch>> geodesic_disc_series(const TriMesh& mesh, uint32_t center,
                                                     const std::vector<size_t>& sizes);

struct BenchRow {
  std::string patch;
  size_t patch_vertices = 0;
  BenchCase bench_case;
  int iterations = 0;
  // Median over the repetitions of the thread CPU time of the whole parameterize() call (the
  // machine is shared: CPU time is what the algorithm costs; Eigen runs single-threaded here).
  double seconds = 0;
  double seconds_min = 0;
  double solve_seconds = 0;  // median of ParamResult::solve_seconds (wall clock, solve only)
  double wall_seconds = 0;   // median of ParamResult::seconds (wall clock, whole call)
  double residual = 0;
  size_t flipped = 0;
  double stretch_l2 = 0;
  double angle_distortion_mean = 0;  // radians
  std::string error;                 // non-empty when the case failed on this patch
};

// Every case on every patch (boundary on `shape`, chord length), `repetitions` >= 1 times each.
std::vector<BenchRow> run_param_benchmark(const std::vector<BenchPatch>& patches,
                                          const std::vector<BenchCase>& cases, int repetitions,
                                          BoundaryShape shape = BoundaryShape::kCircle);

// CSV with a header line: patch, patch_vertices, method, solver, preconditioner, iterations,
// seconds, seconds_min, solve_seconds, wall_seconds, residual, flipped, stretch_l2,
// angle_distortion_mean, error; rows grouped by case, then in patch order.
std::string bench_rows_csv(const std::vector<BenchRow>& rows);

}  // namespace semiwave::param
