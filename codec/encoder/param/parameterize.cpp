#include "codec/encoder/param/parameterize.h"

#include <chrono>
#include <cmath>
#include <string>

#include "codec/common/halfedge.h"
#include "codec/encoder/param/disc_topology.h"
#include "codec/encoder/param/sparse_solve.h"
#include "codec/encoder/param/weights.h"

namespace semiwave::param {
namespace {

constexpr uint32_t kFixed = 0xffffffffu;

bool is_finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// Checks `fixed` against the patch: in range, no duplicates, finite, every boundary vertex.
Status check_fixed(const HalfedgeConnectivity& adjacency, const FixedBoundary& fixed,
                   std::vector<char>* is_fixed) {
  const size_t n = adjacency.vertex_count();
  if (fixed.vertices.size() != fixed.uv.size()) {
    return Status(StatusCode::kInvalidArgument,
                  "fixed boundary has " + std::to_string(fixed.vertices.size()) + " vertices but " +
                      std::to_string(fixed.uv.size()) + " positions");
  }
  is_fixed->assign(n, 0);
  for (size_t k = 0; k < fixed.vertices.size(); ++k) {
    const uint32_t v = fixed.vertices[k];
    if (v >= n) {
      return Status(StatusCode::kInvalidArgument, "fixed vertex " + std::to_string(v) +
                                                      " out of range (" + std::to_string(n) +
                                                      " vertices)");
    }
    if ((*is_fixed)[v]) {
      return Status(StatusCode::kInvalidArgument,
                    "vertex " + std::to_string(v) + " is fixed twice");
    }
    if (!is_finite(fixed.uv[k])) {
      return Status(StatusCode::kInvalidArgument,
                    "fixed vertex " + std::to_string(v) + " has a non-finite position");
    }
    (*is_fixed)[v] = 1;
  }
  size_t boundary = 0, missing = 0;
  uint32_t first_missing = 0;
  for (uint32_t v = 0; v < n; ++v) {
    if (!adjacency.is_boundary_vertex(v)) continue;
    ++boundary;
    if (!(*is_fixed)[v]) {
      if (missing == 0) first_missing = v;
      ++missing;
    }
  }
  if (missing > 0) {
    return Status(
        StatusCode::kInvalidArgument,
        "boundary incomplete: " + std::to_string(missing) + " of " + std::to_string(boundary) +
            " boundary vertices have no fixed position (first: " + std::to_string(first_missing) +
            ")");
  }
  return Status::ok();
}

}  // namespace

const char* weights_name(Weights weights) {
  switch (weights) {
    case Weights::kShapePreserving:
      return "shape-preserving";
    case Weights::kMeanValue:
      return "mean-value";
    case Weights::kHarmonic:
      return "harmonic";
    case Weights::kUniform:
      return "uniform";
  }
  return "unknown";
}

const char* solver_name(Solver solver) {
  switch (solver) {
    case Solver::kBiCgStab:
      return "bicgstab";
    case Solver::kConjugateGradient:
      return "cg";
    case Solver::kDirect:
      return "direct";
  }
  return "unknown";
}

namespace {

// parameterize with the adjacency given (`given`) or built from `triangles`, after the checks
// of the arguments.
Result<ParamResult> parameterize_patch(const std::vector<Vec3>& positions,
                                       const std::vector<Triangle>* triangles,
                                       const HalfedgeConnectivity* given,
                                       const FixedBoundary& fixed, const ParamOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const size_t n = positions.size();
  for (size_t v = 0; v < n; ++v) {
    if (!semiwave::is_finite(positions[v])) {
      return Status(StatusCode::kInvalidArgument,
                    "vertex " + std::to_string(v) + " has a non-finite position");
    }
  }
  if (!(options.tolerance > 0.0) || options.max_iterations <= 0) {
    return Status(StatusCode::kInvalidArgument, "tolerance and max_iterations must be positive");
  }
  if (options.warm_start && options.warm_start->size() != n) {
    return Status(StatusCode::kInvalidArgument,
                  "warm start has " + std::to_string(options.warm_start->size()) +
                      " coordinates for " + std::to_string(n) + " vertices");
  }
  Result<HalfedgeConnectivity> built = HalfedgeConnectivity{};
  if (given == nullptr) {
    built = HalfedgeConnectivity::build(n, *triangles);
    if (!built.is_ok()) return built.status();
  } else if (given->vertex_count() != n) {
    return Status(StatusCode::kInvalidArgument, "the adjacency is not of these positions");
  }
  const HalfedgeConnectivity& adjacency = given ? *given : built.value();
  SEMIWAVE_RETURN_IF_ERROR(check_disc(adjacency));
  std::vector<char> is_fixed;
  SEMIWAVE_RETURN_IF_ERROR(check_fixed(adjacency, fixed, &is_fixed));

  ParamResult result;
  result.uv.assign(n, Vec2{});
  for (size_t k = 0; k < fixed.vertices.size(); ++k) result.uv[fixed.vertices[k]] = fixed.uv[k];

  // Unknowns: the free (interior) vertices, numbered in input order.
  std::vector<uint32_t> unknown(n, kFixed);
  std::vector<uint32_t> free_vertices;
  for (uint32_t v = 0; v < n; ++v) {
    if (!is_fixed[v]) {
      unknown[v] = static_cast<uint32_t>(free_vertices.size());
      free_vertices.push_back(v);
    }
  }
  result.unknowns = free_vertices.size();
  if (free_vertices.empty()) {
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }

  // Rows: w_ii u_i - sum_j w_ij u_j = 0 with w_ii = sum_j w_ij; fixed neighbours go to the
  // right-hand side. Convex weights have w_ii = 1; the Laplacian forms are symmetric.
  const bool symmetric =
      options.weights == Weights::kHarmonic || options.weights == Weights::kUniform;
  const size_t m = free_vertices.size();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(m * 7);
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(static_cast<Eigen::Index>(m), 2);
  std::vector<Vec3> ring_positions;
  std::vector<double> weights;
  for (size_t row = 0; row < m; ++row) {
    const uint32_t v = free_vertices[row];
    const std::vector<uint32_t> ring = adjacency.one_ring(v);
    ring_positions.resize(ring.size());
    for (size_t k = 0; k < ring.size(); ++k) ring_positions[k] = positions[ring[k]];
    if (options.weights == Weights::kHarmonic) {
      cotangent_weights(positions[v], ring_positions, &weights);
    } else if (options.weights == Weights::kUniform) {
      weights.assign(ring.size(), 1.0);
    } else if (!convex_weights(options.weights, positions[v], ring_positions, &weights)) {
      ++result.fallback_vertices;
    }
    double diagonal = 0.0;
    const auto r = static_cast<Eigen::Index>(row);
    for (size_t k = 0; k < ring.size(); ++k) {
      const uint32_t j = ring[k];
      diagonal += weights[k];
      if (unknown[j] == kFixed) {
        rhs(r, 0) += weights[k] * result.uv[j].x;
        rhs(r, 1) += weights[k] * result.uv[j].y;
      } else {
        entries.emplace_back(r, static_cast<Eigen::Index>(unknown[j]), -weights[k]);
      }
    }
    entries.emplace_back(r, r, diagonal);
  }
  SparseMatrix a(static_cast<Eigen::Index>(m), static_cast<Eigen::Index>(m));
  a.setFromTriplets(entries.begin(), entries.end());

  Eigen::MatrixX2d x = Eigen::MatrixX2d::Zero(static_cast<Eigen::Index>(m), 2);
  if (options.warm_start) {
    for (size_t row = 0; row < m; ++row) {
      const Vec2 g = (*options.warm_start)[free_vertices[row]];
      if (is_finite(g)) x.row(static_cast<Eigen::Index>(row)) << g.x, g.y;
    }
  }
  SolveStats stats;
  SEMIWAVE_RETURN_IF_ERROR(solve_sparse(a, rhs, symmetric, options.solver, options.preconditioner,
                                        options.tolerance, options.max_iterations, &x, &stats));
  for (size_t row = 0; row < m; ++row) {
    const auto r = static_cast<Eigen::Index>(row);
    result.uv[free_vertices[row]] = {x(r, 0), x(r, 1)};
  }
  result.iterations = stats.iterations;
  result.residual = stats.residual;
  result.solve_seconds = stats.seconds;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace

Result<ParamResult> parameterize(const std::vector<Vec3>& positions,
                                 const std::vector<Triangle>& triangles, const FixedBoundary& fixed,
                                 const ParamOptions& options) {
  return parameterize_patch(positions, &triangles, nullptr, fixed, options);
}

Result<ParamResult> parameterize(const std::vector<Vec3>& positions,
                                 const HalfedgeConnectivity& adjacency, const FixedBoundary& fixed,
                                 const ParamOptions& options) {
  return parameterize_patch(positions, nullptr, &adjacency, fixed, options);
}

}  // namespace semiwave::param
