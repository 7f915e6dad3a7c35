// Sparse solvers for the parameterization systems A X = B (B has two columns: u and v).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "codec/common/status.h"
#include "codec/encoder/param/parameterize.h"

namespace semiwave::param {

using SparseMatrix = Eigen::SparseMatrix<double>;  // column-major: what SparseLU and LDLT take

struct SolveStats {
  int iterations = 0;   // max over the columns; 0 for the direct solvers
  double residual = 0;  // true relative residual |A X - B|_F / |B|_F
  double seconds = 0;   // preconditioner or factorization + solve
};

// Solves A X = B. `x` holds the initial guess on entry (iterative solvers) and the solution on
// exit. kBiCgStab: Bi-CGSTAB with ILUT (kIncomplete, also kAutomatic) or Jacobi;
// kConjugateGradient: CG with incomplete Cholesky or Jacobi (also kAutomatic), requires
// `symmetric`; kDirect: SimplicialLDLT when `symmetric`, SparseLU otherwise (falls back to SparseLU
// if LDLT meets a zero pivot). Errors: kInvalidArgument for CG on an unsymmetric system,
// kLimitExceeded when an iterative solver does not reach `tolerance` in `max_iterations`, kInternal
// on a numerical breakdown or a singular matrix.
Status solve_sparse(const SparseMatrix& a, const Eigen::MatrixX2d& b, bool symmetric, Solver solver,
                    Preconditioner preconditioner, double tolerance, int max_iterations,
                    Eigen::MatrixX2d* x, SolveStats* stats);

}  // namespace semiwave::param
