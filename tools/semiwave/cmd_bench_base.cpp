// `semiwave bench-base [MESH...] [--repetitions N]`: seconds per base-domain stage (tiling,
// initial curves, straightening, patch parameterization) on each mesh, shape-preserving and
// harmonic weights side by side in one run (median of N runs each): wall seconds per stage, and
// the process CPU seconds of the whole build (wall time is unreliable on a shared machine),
// with the ratio of CPU totals; plus SurfaceLocator build CPU seconds and millions of
// evaluations per CPU second at random domain points.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "codec/encoder/base_domain/base_domain.h"
#include "codec/encoder/base_domain/surface_locator.h"
#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/mesh/mesh_repair.h"
#include "tools/semiwave/command.h"
#include "tools/semiwave/dev_meshes.h"

namespace semiwave::cli {
namespace {

struct BenchBaseArgs {
  std::vector<std::string> meshes;
  int repetitions = 1;
};

struct Row {
  BaseDomain::Seconds seconds;
  double total = 0;
  double cpu = 0;  // process CPU seconds of the whole build (the machine may be shared)
  size_t base_faces = 0, cut_vertices = 0, fallbacks = 0;
  double locator_build = 0, evaluations_per_second = 0;  // CPU, SurfaceLocator
};

// CPU seconds to build a SurfaceLocator and evaluations per CPU second at random domain points.
void time_locator(const BaseDomain& d, Row* row) {
  const std::clock_t start = std::clock();
  const SurfaceLocator locator(d);
  row->locator_build = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> unit(0, 1);
  const size_t n = 1000000;
  std::vector<DomainPoint> points(n);
  for (DomainPoint& p : points) {
    p.face = static_cast<uint32_t>(rng() % d.charts.size());
    p.u = unit(rng), p.v = unit(rng);
    if (p.u + p.v > 1) p.u = 1 - p.u, p.v = 1 - p.v;
  }
  Vec3 sum;
  const std::clock_t eval_start = std::clock();
  for (const DomainPoint& p : points) sum += locator.evaluate(p);
  const double seconds = static_cast<double>(std::clock() - eval_start) / CLOCKS_PER_SEC;
  row->evaluations_per_second = seconds > 0 && is_finite(sum) ? n / seconds : 0;
}

Result<Row> run_once(const TriMesh& mesh, param::Weights weights, int repetitions) {
  std::vector<Row> rows;
  for (int r = 0; r < repetitions; ++r) {
    BaseDomainOptions options;
    options.weights = weights;
    const std::clock_t cpu_start = std::clock();
    auto domain = build_base_domain(mesh, options);
    const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    if (!domain.is_ok()) return domain.status();
    const BaseDomain& d = domain.value();
    Row row;
    row.seconds = d.seconds;
    row.total =
        d.seconds.tiling + d.seconds.curves + d.seconds.straightening + d.seconds.parameterization;
    row.cpu = cpu;
    row.base_faces = d.base.face_count();
    row.cut_vertices = d.stats.cut_vertices;
    row.fallbacks = d.stats.param_fallbacks;
    if (r == 0) time_locator(d, &row);
    rows.push_back(row);
  }
  const double build = rows[0].locator_build, rate = rows[0].evaluations_per_second;
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.total < b.total; });
  Row median = rows[rows.size() / 2];
  median.locator_build = build;
  median.evaluations_per_second = rate;
  return median;
}

int run_bench_base(BenchBaseArgs args) {
  if (args.meshes.empty()) args.meshes = dev_mesh_paths();
  std::printf("%-20s %7s %6s %-16s %7s %7s %7s %7s %7s %7s %8s %5s %6s %7s\n", "mesh", "faces",
              "base", "weights", "tiling", "curves", "straig", "param", "total", "cpu", "cut_vert",
              "fallb", "loc_s", "Meval/s");
  double sum[2] = {0, 0};
  for (const std::string& path : args.meshes) {
    auto mesh = read_mesh_for_codec(path);
    if (!mesh.is_ok()) return report_error(mesh.status());
    const std::string name = std::filesystem::path(path).stem().string();
    double totals[2] = {0, 0};
    int i = 0;
    for (param::Weights w : {param::Weights::kShapePreserving, param::Weights::kHarmonic}) {
      auto row = run_once(mesh.value(), w, std::max(1, args.repetitions));
      if (!row.is_ok()) {
        std::printf("%-20s %s: %s\n", name.c_str(), param::weights_name(w),
                    row.status().to_string().c_str());
        ++i;
        continue;
      }
      const Row& r = row.value();
      std::printf(
          "%-20s %7zu %6zu %-16s %7.3f %7.3f %7.3f %7.3f %7.3f %7.3f %8zu %5zu %6.3f %7.2f\n",
          name.c_str(), mesh.value().face_count(), r.base_faces, param::weights_name(w),
          r.seconds.tiling, r.seconds.curves, r.seconds.straightening, r.seconds.parameterization,
          r.total, r.cpu, r.cut_vertices, r.fallbacks, r.locator_build,
          r.evaluations_per_second * 1e-6);
      totals[i] = r.cpu;
      sum[i] += r.cpu;
      ++i;
    }
    if (totals[0] > 0 && totals[1] > 0) {
      std::printf("%-20s harmonic / shape-preserving CPU time: %.2f\n", name.c_str(),
                  totals[1] / totals[0]);
    }
    std::fflush(stdout);
  }
  if (sum[0] > 0 && sum[1] > 0) {
    std::printf("all meshes (CPU): shape-preserving %.3f s, harmonic %.3f s, ratio %.2f\n", sum[0],
                sum[1], sum[1] / sum[0]);
  }
  return 0;
}

void setup_bench_base(CLI::App& app) {
  auto args = std::make_shared<BenchBaseArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bench-base", "Time the base-domain stages per mesh, shape-preserving vs harmonic");
  cmd->add_option("meshes", args->meshes, "Meshes (default: the dev meshes in SEMIWAVE_DATA_DIR)");
  cmd->add_option("--repetitions", args->repetitions, "Runs per configuration (median reported)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->callback([args] { exit_code() = run_bench_base(*args); });
}

}  // namespace

SEMIWAVE_REGISTER_COMMAND("bench-base", setup_bench_base);

}  // namespace semiwave::cli
