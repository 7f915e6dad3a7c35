#include "codec/encoder/param/param_benchmark.h"

#include <algorithm>
#include <cstdio>
#include <ctime>

#include "codec/common/halfedge.h"
#include "codec/encoder/param/distortion.h"
#include "codec/encoder/param/geodesic_disc.h"

namespace semiwave::param {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// CPU time of this thread: on a shared machine, wall time mostly measures the other processes.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

bool is_symmetric(Weights w) { return w == Weights::kHarmonic || w == Weights::kUniform; }

}  // namespace

std::string preconditioner_label(const BenchCase& c) {
  if (c.solver == Solver::kDirect) return is_symmetric(c.weights) ? "ldlt" : "lu";
  const bool jacobi =
      c.preconditioner == Preconditioner::kDiagonal ||
      (c.preconditioner == Preconditioner::kAutomatic && c.solver == Solver::kConjugateGradient);
  if (jacobi) return "jacobi";
  return c.solver == Solver::kConjugateGradient ? "ic" : "ilut";
}

std::string bench_case_label(const BenchCase& c) {
  return std::string(weights_name(c.weights)) + "/" + solver_name(c.solver) + "-" +
         preconditioner_label(c);
}

std::vector<BenchCase> default_bench_cases() {
  using W = Weights;
  using S = Solver;
  using P = Preconditioner;
  return {
      {W::kShapePreserving, S::kBiCgStab, P::kIncomplete},
      {W::kHarmonic, S::kConjugateGradient, P::kIncomplete},
      {W::kShapePreserving, S::kDirect, P::kIncomplete},
      {W::kHarmonic, S::kDirect, P::kIncomplete},
      {W::kShapePreserving, S::kBiCgStab, P::kDiagonal},
      {W::kHarmonic, S::kConjugateGradient, P::kDiagonal},
      {W::kHarmonic, S::kBiCgStab, P::kIncomplete},
      {W::kMeanValue, S::kBiCgStab, P::kIncomplete},
      {W::kUniform, S::kConjugateGradient, P::kDiagonal},
  };
}

Result<std::vector<BenchPatch>> geodesic_disc_series(const TriMesh& mesh, uint32_t center,
                                                     const std::vector<size_t>& sizes) {
  auto adjacency = HalfedgeConnectivity::build(mesh.vertex_count(), mesh.triangles);
  if (!adjacency.is_ok()) return adjacency.status();
  std::vector<BenchPatch> patches;
  for (size_t n : sizes) {
    auto disc = cut_geodesic_disc(mesh, adjacency.value(), center, n);
    if (!disc.is_ok()) return disc.status();
    patches.push_back({"disc" + std::to_string(n), std::move(disc.value().patch)});
  }
  return patches;
}

std::vector<BenchRow> run_param_benchmark(const std::vector<BenchPatch>& patches,
                                          const std::vector<BenchCase>& cases, int repetitions,
                                          BoundaryShape shape) {
  std::vector<BenchRow> rows;
  for (const BenchPatch& patch : patches) {
    const size_t first = rows.size();
    for (const BenchCase& c : cases) {
      BenchRow row;
      row.patch = patch.name;
      row.patch_vertices = patch.mesh.vertex_count();
      row.bench_case = c;
      rows.push_back(row);
    }
    auto adjacency = HalfedgeConnectivity::build(patch.mesh.vertex_count(), patch.mesh.triangles);
    const auto loops = adjacency.is_ok() ? adjacency.value().boundary_loops()
                                         : std::vector<std::vector<uint32_t>>{};
    const FixedBoundary fixed = loops.size() == 1
                                    ? map_boundary_to_shape(patch.mesh.positions, loops[0], shape)
                                    : FixedBoundary{};
    if (fixed.vertices.empty()) {
      for (size_t i = first; i < rows.size(); ++i) rows[i].error = "patch is not a disc";
      continue;
    }
    std::vector<std::vector<double>> seconds(cases.size()), wall(cases.size()),
        solve_seconds(cases.size());
    // Interleaved: repetition r runs every case once, so load changes hit all cases alike.
    for (int r = 0; r < std::max(repetitions, 1); ++r) {
      for (size_t i = 0; i < cases.size(); ++i) {
        BenchRow& row = rows[first + i];
        if (!row.error.empty()) continue;
        ParamOptions options;
        options.weights = cases[i].weights;
        options.solver = cases[i].solver;
        options.preconditioner = cases[i].preconditioner;
        const double cpu_start = thread_cpu_seconds();
        auto result = parameterize(patch.mesh.positions, patch.mesh.triangles, fixed, options);
        const double cpu = thread_cpu_seconds() - cpu_start;
        if (!result.is_ok()) {
          row.error = result.status().to_string();
          continue;
        }
        seconds[i].push_back(cpu);
        wall[i].push_back(result.value().seconds);
        solve_seconds[i].push_back(result.value().solve_seconds);
        if (r == 0) {
          row.iterations = result.value().iterations;
          row.residual = result.value().residual;
          const Distortion d =
              measure_distortion(patch.mesh.positions, patch.mesh.triangles, result.value().uv);
          row.flipped = d.flipped;
          row.stretch_l2 = d.stretch_l2;
          row.angle_distortion_mean = d.angle_mean;
        }
      }
    }
    for (size_t i = 0; i < cases.size(); ++i) {
      BenchRow& row = rows[first + i];
      if (seconds[i].empty()) continue;
      row.seconds = median(seconds[i]);
      row.seconds_min = *std::min_element(seconds[i].begin(), seconds[i].end());
      row.solve_seconds = median(solve_seconds[i]);
      row.wall_seconds = median(wall[i]);
    }
  }
  return rows;
}

std::string bench_rows_csv(const std::vector<BenchRow>& rows) {
  std::string csv =
      "patch,patch_vertices,method,solver,preconditioner,iterations,seconds,seconds_min,"
      "solve_seconds,wall_seconds,residual,flipped,stretch_l2,angle_distortion_mean,error\n";
  // Grouped by case (in order of first appearance), so each case's rows are contiguous.
  std::vector<std::string> order;
  for (const BenchRow& r : rows) {
    const std::string label = bench_case_label(r.bench_case);
    if (std::find(order.begin(), order.end(), label) == order.end()) order.push_back(label);
  }
  std::vector<const BenchRow*> sorted;
  for (const std::string& label : order) {
    for (const BenchRow& r : rows) {
      if (bench_case_label(r.bench_case) == label) sorted.push_back(&r);
    }
  }
  char line[512];
  for (const BenchRow* row : sorted) {
    const BenchRow& r = *row;
    std::string error = r.error;
    std::replace(error.begin(), error.end(), ',', ';');
    std::replace(error.begin(), error.end(), '\n', ' ');
    std::snprintf(line, sizeof line, "%s,%zu,%s,%s,%s,%d,%.6g,%.6g,%.6g,%.6g,%.3g,%zu,%.6g,%.6g,",
                  r.patch.c_str(), r.patch_vertices, weights_name(r.bench_case.weights),
                  solver_name(r.bench_case.solver), preconditioner_label(r.bench_case).c_str(),
                  r.iterations, r.seconds, r.seconds_min, r.solve_seconds, r.wall_seconds,
                  r.residual, r.flipped, r.stretch_l2, r.angle_distortion_mean);
    csv += line;
    csv += error + "\n";
  }
  return csv;
}

}  // namespace semiwave::param
