// `semiwave bench-param [MESH] [--out DIR] [--sizes ...] [--patches FILE...] [--repetitions N]`:
// the seed paper's Figure 2 -- parameterization time against patch size -- for shape-preserving
// + Bi-CGSTAB against harmonic + CG (and both with direct solvers, plus controls), measured side
// by side in one run. Writes DIR/param_bench.csv and, with gnuplot, DIR/param_time.svg and
// DIR/param_distortion.svg (tools/plot/param_bench.gp); prints the time ratios.
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/param/param_benchmark.h"
#include "tools/semiwave/command.h"

namespace semiwave::cli {
namespace {

struct BenchParamOptions {
  std::string mesh;
  std::string out = "bench-param";
  std::vector<size_t> sizes = {100, 200, 500, 1000, 2000, 5000, 10000, 20000};
  std::vector<std::string> patches;
  int repetitions = 3;
  long center = -1;
  param::BoundaryShape boundary = param::BoundaryShape::kCircle;
};

std::string default_mesh() {
  const char* dir = std::getenv("SEMIWAVE_DATA_DIR");
  if (dir && *dir) return std::string(dir) + "/bunny00.off";
  const char* home = std::getenv("HOME");
  return std::string(home ? home : ".") + "/.cache/semiwave/meshes/bunny00.off";
}

// The plot script ships in the source tree next to this file's folder.
std::string plot_script() {
  const char* source = std::getenv("SEMIWAVE_SOURCE_DIR");
  if (source && *source) return std::string(source) + "/tools/plot/param_bench.gp";
  std::string here = __FILE__;
  const size_t slash = here.find_last_of('/');
  if (slash != std::string::npos) here.resize(slash);
  return here + "/../plot/param_bench.gp";
}

bool file_exists(const std::string& path) {
  struct stat s;
  return ::stat(path.c_str(), &s) == 0;
}

// Median of the per-patch ratios t(slow) / t(fast) over patches where both ran.
double median_ratio(const std::vector<param::BenchRow>& rows, const std::string& numerator,
                    const std::string& denominator, std::vector<double>* per_patch) {
  std::map<std::string, double> num, den;
  for (const param::BenchRow& r : rows) {
    if (!r.error.empty()) continue;
    const std::string label = param::bench_case_label(r.bench_case);
    if (label == numerator) num[r.patch] = r.seconds;
    if (label == denominator) den[r.patch] = r.seconds;
  }
  std::vector<double> ratios;
  for (const param::BenchRow& r : rows) {
    if (param::bench_case_label(r.bench_case) != denominator || !num.count(r.patch) ||
        !den.count(r.patch) || den[r.patch] <= 0.0) {
      continue;
    }
    ratios.push_back(num[r.patch] / den[r.patch]);
  }
  if (per_patch) *per_patch = ratios;
  if (ratios.empty()) return 0.0;
  std::vector<double> sorted = ratios;
  std::sort(sorted.begin(), sorted.end());
  const size_t n = sorted.size();
  return n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
}

int run_bench_param(const BenchParamOptions& options) {
  std::vector<param::BenchPatch> patches;
  if (!options.patches.empty()) {
    for (const std::string& path : options.patches) {
      Result<TriMesh> mesh = read_mesh(path);
      if (!mesh.is_ok()) return report_error(mesh.status());
      patches.push_back({path.substr(path.find_last_of('/') + 1), std::move(mesh.value())});
    }
  } else {
    const std::string path = options.mesh.empty() ? default_mesh() : options.mesh;
    Result<TriMesh> mesh = read_mesh(path);
    if (!mesh.is_ok()) return report_error(mesh.status());
    const TriMesh& m = mesh.value();
    uint32_t center = 0;
    if (options.center >= 0) {
      center = static_cast<uint32_t>(options.center);
    } else {  // the vertex nearest the bounding-box centre: deterministic, well inside
      const BoundingBox box = bounding_box(m.positions);
      const Vec3 mid = 0.5 * (box.min + box.max);
      double best = -1.0;
      for (uint32_t v = 0; v < m.vertex_count(); ++v) {
        const double d = distance(m.positions[v], mid);
        if (best < 0.0 || d < best) best = d, center = v;
      }
    }
    auto series = param::geodesic_disc_series(m, center, options.sizes);
    if (!series.is_ok()) return report_error(series.status());
    patches = std::move(series.value());
    std::cout << "geodesic discs from " << path << " around vertex " << center << "\n";
  }

  const std::vector<param::BenchCase> cases = param::default_bench_cases();
  const std::vector<param::BenchRow> rows =
      param::run_param_benchmark(patches, cases, options.repetitions, options.boundary);

  ::mkdir(options.out.c_str(), 0755);
  const std::string csv_path = options.out + "/param_bench.csv";
  {
    std::ofstream csv(csv_path);
    csv << param::bench_rows_csv(rows);
    if (!csv) return report_error(Status(StatusCode::kIoError, "cannot write " + csv_path));
  }

  std::printf("%-8s %-34s %6s %9s %9s %7s %10s %9s\n", "vertices", "case", "iters", "cpu_s",
              "wall_s", "flipped", "angle_mean", "stretch");
  for (const param::BenchRow& r : rows) {
    if (!r.error.empty()) {
      std::printf("%-8zu %-40s FAILED: %s\n", r.patch_vertices,
                  param::bench_case_label(r.bench_case).c_str(), r.error.c_str());
      continue;
    }
    std::printf("%-8zu %-34s %6d %9.5f %9.5f %7zu %10.5f %9.4f\n", r.patch_vertices,
                param::bench_case_label(r.bench_case).c_str(), r.iterations, r.seconds,
                r.wall_seconds, r.flipped, r.angle_distortion_mean, r.stretch_l2);
  }
  struct Ratio {
    const char* what;
    const char* numerator;
    const char* denominator;
  };
  const Ratio ratios[] = {
      {"harmonic+CG(IC) / shape-preserving+Bi-CGSTAB(ILUT)", "harmonic/cg-ic",
       "shape-preserving/bicgstab-ilut"},
      {"harmonic+CG(Jacobi) / shape-preserving+Bi-CGSTAB(Jacobi)", "harmonic/cg-jacobi",
       "shape-preserving/bicgstab-jacobi"},
      {"harmonic+LDLT / shape-preserving+LU (direct)", "harmonic/direct-ldlt",
       "shape-preserving/direct-lu"},
      {"harmonic+Bi-CGSTAB(ILUT) / shape-preserving+Bi-CGSTAB(ILUT) (same solver)",
       "harmonic/bicgstab-ilut", "shape-preserving/bicgstab-ilut"},
      {"shape-preserving: Bi-CGSTAB(Jacobi) / Bi-CGSTAB(ILUT)", "shape-preserving/bicgstab-jacobi",
       "shape-preserving/bicgstab-ilut"},
      {"harmonic: CG(Jacobi) / CG(IC)", "harmonic/cg-jacobi", "harmonic/cg-ic"},
      {"shape-preserving: LU / Bi-CGSTAB(ILUT)", "shape-preserving/direct-lu",
       "shape-preserving/bicgstab-ilut"},
  };
  std::cout << "\nCPU time ratios (median over patches of per-patch medians; > 1: the second is "
               "faster; per patch in brackets, smallest patch first)\n";
  for (const Ratio& r : ratios) {
    std::vector<double> per_patch;
    const double median = median_ratio(rows, r.numerator, r.denominator, &per_patch);
    std::printf("  %-75s %6.3f  [", r.what, median);
    for (size_t i = 0; i < per_patch.size(); ++i) std::printf("%s%.2f", i ? " " : "", per_patch[i]);
    std::printf("]\n");
  }

  const std::string script = plot_script();
  if (!file_exists(script)) {
    std::cerr << "semiwave: warning: plot script " << script << " not found; CSV only\n";
  } else {
    const std::string command =
        "gnuplot -e \"csv='" + csv_path + "'; outdir='" + options.out + "'\" '" + script + "'";
    if (std::system(command.c_str()) != 0) {
      std::cerr << "semiwave: warning: gnuplot failed (" << command << "); CSV only\n";
    } else {
      std::cout << "plots: " << options.out << "/param_time.svg, " << options.out
                << "/param_distortion.svg, " << options.out << "/param_stretch.svg\n";
    }
  }
  std::cout << "csv: " << csv_path << "\n";
  return 0;
}

}  // namespace

void setup_bench_param(CLI::App& app) {
  auto options = std::make_shared<BenchParamOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench-param", "Benchmark parameterization time against patch size (seed paper, Fig. 2)");
  cmd->add_option("MESH", options->mesh,
                  "mesh to cut geodesic discs from (default: bunny00.off of the test data)");
  cmd->add_option("--out", options->out, "output directory (default ./bench-param)");
  cmd->add_option("--sizes", options->sizes, "disc sizes in vertices")->delimiter(',');
  cmd->add_option("--patches", options->patches, "disc meshes to use instead of generated discs");
  cmd->add_option("--repetitions", options->repetitions, "runs per case and patch (median)")
      ->check(CLI::Range(1, 100));
  cmd->add_option("--center", options->center, "disc centre vertex (default: nearest bbox centre)");
  const std::map<std::string, param::BoundaryShape> shapes = {
      {"circle", param::BoundaryShape::kCircle},
      {"triangle", param::BoundaryShape::kTriangle},
      {"square", param::BoundaryShape::kSquare}};
  cmd->add_option("--boundary", options->boundary, "boundary polygon (default circle)")
      ->transform(CLI::CheckedTransformer(shapes, CLI::ignore_case));
  cmd->callback([options]() { exit_code() = run_bench_param(*options); });
}

SEMIWAVE_REGISTER_COMMAND("bench-param", setup_bench_param);

}  // namespace semiwave::cli
