#include "codec/encoder/param/sparse_solve.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <algorithm>
#include <chrono>
#include <string>

namespace semiwave::param {
namespace {

std::string describe_failure(const char* name, Eigen::ComputationInfo info, int iterations,
                             double error, double tolerance) {
  std::string s =
      std::string(name) + (info == Eigen::NoConvergence ? " did not converge" : " broke down");
  s += " after " + std::to_string(iterations) + " iterations (relative residual " +
       std::to_string(error) + ", tolerance " + std::to_string(tolerance) + ")";
  return s;
}

// Runs an Eigen iterative solver column by column, keeping one preconditioner for both.
template <typename IterativeSolver>
Status run_iterative(const char* name, const SparseMatrix& a, const Eigen::MatrixX2d& b,
                     double tolerance, int max_iterations, Eigen::MatrixX2d* x, int* iterations) {
  IterativeSolver solver;
  solver.setTolerance(tolerance);
  solver.setMaxIterations(max_iterations);
  solver.compute(a);
  if (solver.info() != Eigen::Success) {
    return Status(StatusCode::kInternal, std::string(name) + ": preconditioner setup failed");
  }
  *iterations = 0;
  for (int c = 0; c < 2; ++c) {
    const Eigen::VectorXd guess = x->col(c);
    Eigen::VectorXd solution = solver.solveWithGuess(b.col(c), guess);
    const int used = static_cast<int>(solver.iterations());
    *iterations = std::max(*iterations, used);
    if (solver.info() != Eigen::Success) {
      return Status(solver.info() == Eigen::NoConvergence ? StatusCode::kLimitExceeded
                                                          : StatusCode::kInternal,
                    describe_failure(name, solver.info(), used, solver.error(), tolerance));
    }
    x->col(c) = solution;
  }
  return Status::ok();
}

}  // namespace

Status solve_sparse(const SparseMatrix& a, const Eigen::MatrixX2d& b, bool symmetric, Solver solver,
                    Preconditioner preconditioner, double tolerance, int max_iterations,
                    Eigen::MatrixX2d* x, SolveStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  int iterations = 0;
  if (preconditioner == Preconditioner::kAutomatic) {  // see parameterize.h for the measurement
    preconditioner =
        solver == Solver::kBiCgStab ? Preconditioner::kIncomplete : Preconditioner::kDiagonal;
  }
  if (solver == Solver::kBiCgStab) {
    if (preconditioner == Preconditioner::kIncomplete) {
      SEMIWAVE_RETURN_IF_ERROR(
          (run_iterative<Eigen::BiCGSTAB<SparseMatrix, Eigen::IncompleteLUT<double>>>(
              "Bi-CGSTAB (ILUT)", a, b, tolerance, max_iterations, x, &iterations)));
    } else {
      SEMIWAVE_RETURN_IF_ERROR(
          (run_iterative<Eigen::BiCGSTAB<SparseMatrix, Eigen::DiagonalPreconditioner<double>>>(
              "Bi-CGSTAB (Jacobi)", a, b, tolerance, max_iterations, x, &iterations)));
    }
  } else if (solver == Solver::kConjugateGradient) {
    if (!symmetric) {
      return Status(StatusCode::kInvalidArgument,
                    "conjugate gradients need a symmetric system: use harmonic or uniform "
                    "weights, or Bi-CGSTAB / direct");
    }
    constexpr int kLower = Eigen::Lower;
    constexpr int kBoth = Eigen::Lower | Eigen::Upper;
    if (preconditioner == Preconditioner::kIncomplete) {
      SEMIWAVE_RETURN_IF_ERROR(
          (run_iterative<Eigen::ConjugateGradient<SparseMatrix, kBoth,
                                                  Eigen::IncompleteCholesky<double, kLower>>>(
              "CG (incomplete Cholesky)", a, b, tolerance, max_iterations, x, &iterations)));
    } else {
      SEMIWAVE_RETURN_IF_ERROR(
          (run_iterative<
              Eigen::ConjugateGradient<SparseMatrix, kBoth, Eigen::DiagonalPreconditioner<double>>>(
              "CG (Jacobi)", a, b, tolerance, max_iterations, x, &iterations)));
    }
  } else {
    bool solved = false;
    if (symmetric) {
      Eigen::SimplicialLDLT<SparseMatrix> ldlt(a);
      if (ldlt.info() == Eigen::Success) {
        *x = ldlt.solve(b);
        solved = ldlt.info() == Eigen::Success && x->allFinite();
      }
    }
    if (!solved) {
      Eigen::SparseLU<SparseMatrix> lu;
      lu.compute(a);
      if (lu.info() != Eigen::Success) {
        return Status(StatusCode::kInternal, "SparseLU failed: " + lu.lastErrorMessage());
      }
      *x = lu.solve(b);
      if (lu.info() != Eigen::Success) {
        return Status(StatusCode::kInternal, "SparseLU solve failed");
      }
    }
  }
  stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stats->iterations = iterations;
  const double b_norm = b.norm();
  stats->residual = b_norm > 0.0 ? (a * *x - b).norm() / b_norm : (a * *x - b).norm();
  if (!x->allFinite()) {
    return Status(StatusCode::kInternal, "solver produced non-finite coordinates");
  }
  return Status::ok();
}

}  // namespace semiwave::param
