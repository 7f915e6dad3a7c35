// `semiwave bench MESH [--levels J] [--step S] [--repeat R] [--json] [--metric] [--no-param]`:
// one run, side by side on one mesh:
//   * encode time per stage: tiling, straightening, parameterization (the base domain's split),
//     base coding (Draco), resampling (remesh), analysis (closed-loop wavelets), entropy coding;
//   * decode throughput per level: the stream fed to the decoder library level by level as a
//     viewer receives it (median of R runs), new vertices and output triangles per second;
//   * peak memory (getrusage high-water mark) after encoding and after decoding;
//   * the seed's Figure 2 ratio: shape-preserving + Bi-CGSTAB against harmonic + CG on the same
//     geodesic-disc patches of MESH (param::run_param_benchmark, as `semiwave bench-param`);
//   * --metric: the distance metric's cost and its PSNR spread over seeds per sample count
//     (the rd suite's default sample count comes from this).
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "codec/decoder/semiwave_decoder.hpp"
#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/mesh/mesh_repair.h"
#include "codec/encoder/metric/surface_distance.h"
#include "codec/encoder/param/param_benchmark.h"
#include "codec/encoder/rd/draco_coder.h"
#include "tools/semiwave/command.h"
#include "tools/semiwave/rd_semiwave_codec.h"

namespace semiwave::cli {
namespace {

struct BenchArgs {
  std::string mesh;
  int levels = 4;
  double step = 1.0 / 2048;
  int repeat = 5;
  bool json = false;
  bool metric = false;
  bool no_param = false;
  std::vector<size_t> param_sizes = {500, 2000, 8000};
};

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: KiB
}

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

struct LevelDecode {
  size_t bytes = 0, vertices = 0, triangles = 0;
  double seconds = 0;  // median over the repeats: feeding this level's bytes + reading its mesh
};

Result<std::vector<LevelDecode>> bench_decode(const stream::EncodedStream& encoded, int repeat) {
  const stream::StreamStatistics& stats = encoded.stats;
  std::vector<std::vector<double>> times(stats.level_bytes.size());
  std::vector<LevelDecode> levels(stats.level_bytes.size());
  for (int r = 0; r < repeat; ++r) {
    Decoder decoder;
    size_t fed = 0, end = stats.preamble_and_header_bytes;
    for (size_t j = 0; j < levels.size(); ++j) {
      end += stats.level_bytes[j];
      std::vector<float> xyz;
      std::vector<uint32_t> indices;
      const auto t0 = std::chrono::steady_clock::now();
      swv_status s = decoder.feed(encoded.bytes.data() + fed, end - fed);
      if (s == SWV_OK) s = decoder.mesh(static_cast<int>(j), &xyz, &indices);
      times[j].push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      if (s != SWV_OK) {
        return Status(StatusCode::kInternal, "decoder failed at level " + std::to_string(j) + ": " +
                                                 decoder.error_message());
      }
      fed = end;
      levels[j].bytes = stats.level_bytes[j];
      levels[j].vertices = xyz.size() / 3;
      levels[j].triangles = indices.size() / 3;
    }
  }
  for (size_t j = 0; j < levels.size(); ++j) levels[j].seconds = median(times[j]);
  return levels;
}

struct MetricRow {
  size_t samples = 0;
  double psnr_min = 0, psnr_max = 0, cpu_seconds = 0;
};

// PSNR of a Draco 8-bit copy (the kind of error the suite measures) over 5 seeds.
std::vector<MetricRow> bench_metric(const TriMesh& mesh) {
  rd::DracoSettings settings;
  settings.quantization_bits = 8;
  std::vector<MetricRow> rows;
  auto bytes = rd::draco_encode(mesh, settings);
  if (!bytes.is_ok()) return rows;
  auto decoded = rd::draco_decode(bytes.value());
  if (!decoded.is_ok()) return rows;
  for (size_t n : {10000, 20000, 50000, 200000}) {
    MetricRow row;
    row.samples = n;
    row.psnr_min = 1e300;
    row.psnr_max = -1e300;
    const double t0 = cpu_seconds();
    for (uint64_t seed = 1; seed <= 5; ++seed) {
      DistanceOptions o;
      o.samples = n;
      o.seed = seed;
      const double psnr = surface_distance(mesh, decoded.value(), o).psnr;
      row.psnr_min = std::min(row.psnr_min, psnr);
      row.psnr_max = std::max(row.psnr_max, psnr);
    }
    row.cpu_seconds = (cpu_seconds() - t0) / 5;
    rows.push_back(row);
  }
  return rows;
}

struct ParamRatio {
  size_t vertices = 0;
  double shape_preserving_bicgstab = 0, harmonic_cg = 0;
};

Result<std::vector<ParamRatio>> bench_param(const TriMesh& m, const std::vector<size_t>& sizes) {
  // The disc centre: the vertex nearest the bounding-box centre, as bench-param picks it.
  const BoundingBox box = bounding_box(m.positions);
  const Vec3 mid = 0.5 * (box.min + box.max);
  uint32_t center = 0;
  double best = -1;
  for (uint32_t v = 0; v < m.vertex_count(); ++v) {
    const double d = distance(m.positions[v], mid);
    if (best < 0 || d < best) best = d, center = v;
  }
  std::vector<size_t> usable;
  for (size_t s : sizes) {
    if (s < m.vertex_count() / 2) usable.push_back(s);
  }
  auto series = param::geodesic_disc_series(m, center, usable);
  if (!series.is_ok()) return series.status();
  param::BenchCase sp;  // defaults: shape-preserving, Bi-CGSTAB
  param::BenchCase harmonic;
  harmonic.weights = param::Weights::kHarmonic;
  harmonic.solver = param::Solver::kConjugateGradient;
  const auto rows = param::run_param_benchmark(series.value(), {sp, harmonic}, 3);
  std::vector<ParamRatio> out;
  for (const param::BenchRow& r : rows) {
    if (!r.error.empty()) return Status(StatusCode::kInternal, r.patch + ": " + r.error);
    auto it = std::find_if(out.begin(), out.end(),
                           [&](const ParamRatio& p) { return p.vertices == r.patch_vertices; });
    if (it == out.end()) it = out.insert(out.end(), ParamRatio{r.patch_vertices, 0, 0});
    (r.bench_case.weights == param::Weights::kHarmonic ? it->harmonic_cg
                                                       : it->shape_preserving_bicgstab) = r.seconds;
  }
  return out;
}

int run_bench(const BenchArgs& args) {
  auto mesh = read_mesh_for_codec(args.mesh);
  if (!mesh.is_ok()) return report_error(mesh.status());
  const TriMesh& input = mesh.value();
  nlohmann::json j;
  j["mesh"] = args.mesh;
  j["vertices"] = input.positions.size();

  SemiwaveRdOptions options;
  options.stream.levels = args.levels;
  Result<PreparedSemiwave> prepared = prepare_semiwave(input, options, args.step);
  if (!prepared.is_ok()) return report_error(prepared.status());
  Result<stream::EncodedStream> encoded = encode_prepared(prepared.value(), options, args.step);
  if (!encoded.is_ok()) return report_error(encoded.status());
  const double encode_peak = peak_rss_mib();
  const PreparedSemiwave::Seconds& s = prepared.value().seconds;
  const stream::StreamStatistics& stats = encoded.value().stats;
  const std::vector<std::pair<const char*, double>> stages = {
      {"tiling", s.tiling},
      {"straightening", s.straightening},
      {"parameterization", s.parameterization},
      {"base domain (total)", s.base_domain},
      {"base coding (Draco)", s.base_coding},
      {"resampling", s.resampling},
      {"analysis (closed loop)", stats.closed_loop_seconds},
      {"entropy coding", stats.entropy_seconds}};
  for (const auto& [name, seconds] : stages) j["encode_seconds"][name] = seconds;
  j["stream_bytes"] = encoded.value().bytes.size();
  j["base_faces"] = prepared.value().base_faces;
  j["base_bits"] = prepared.value().base_bits;

  auto decoded = bench_decode(encoded.value(), std::max(1, args.repeat));
  if (!decoded.is_ok()) return report_error(decoded.status());
  const double decode_peak = peak_rss_mib();
  j["peak_rss_mib"] = {{"after_encode", encode_peak}, {"after_decode", decode_peak}};

  if (!args.json) {
    std::printf("%s: %zu vertices, %zu base faces, J = %d, step 1/%.0f, %zu stream bytes\n",
                args.mesh.c_str(), input.positions.size(), prepared.value().base_faces, args.levels,
                1.0 / args.step, encoded.value().bytes.size());
    std::printf("\nencode stage                 seconds (wall)\n");
    for (const auto& [name, seconds] : stages) std::printf("  %-26s %9.3f\n", name, seconds);
    std::printf("\ndecode level  bytes   vertices  triangles  seconds   Mvert/s   Mtri/s\n");
  }
  size_t previous_vertices = 0;
  for (size_t level = 0; level < decoded.value().size(); ++level) {
    const LevelDecode& d = decoded.value()[level];
    const double new_vertices = static_cast<double>(d.vertices - previous_vertices);
    previous_vertices = d.vertices;
    const double vps = d.seconds > 0 ? new_vertices / d.seconds / 1e6 : 0;
    const double tps = d.seconds > 0 ? static_cast<double>(d.triangles) / d.seconds / 1e6 : 0;
    j["decode"].push_back({{"level", level},
                           {"bytes", d.bytes},
                           {"vertices", d.vertices},
                           {"triangles", d.triangles},
                           {"seconds", d.seconds},
                           {"new_vertices_per_second", vps * 1e6},
                           {"triangles_per_second", tps * 1e6}});
    if (!args.json) {
      std::printf("  %5zu %8zu %10zu %10zu %9.5f %9.2f %8.2f\n", level, d.bytes, d.vertices,
                  d.triangles, d.seconds, vps, tps);
    }
  }
  if (!args.json) {
    std::printf(
        "\npeak memory (getrusage maxrss): %.1f MiB after encoding, %.1f MiB after "
        "decoding\n",
        encode_peak, decode_peak);
  }

  if (!args.no_param) {
    auto ratios = bench_param(input, args.param_sizes);
    if (!ratios.is_ok()) return report_error(ratios.status());
    if (!args.json) {
      std::printf(
          "\nFigure 2 (CPU s, median of 3): patch  shape-preserving+BiCGSTAB  "
          "harmonic+CG  ratio\n");
    }
    for (const ParamRatio& r : ratios.value()) {
      const double ratio = r.harmonic_cg > 0 ? r.shape_preserving_bicgstab / r.harmonic_cg : 0;
      j["figure2"].push_back({{"vertices", r.vertices},
                              {"shape_preserving_bicgstab_seconds", r.shape_preserving_bicgstab},
                              {"harmonic_cg_seconds", r.harmonic_cg},
                              {"ratio", ratio}});
      if (!args.json) {
        std::printf("  %28zu %26.5f %12.5f %6.2f\n", r.vertices, r.shape_preserving_bicgstab,
                    r.harmonic_cg, ratio);
      }
    }
  }

  if (args.metric) {
    if (!args.json) {
      std::printf(
          "\nmetric vs Draco q8 copy, 5 seeds: samples  PSNR range (dB)  spread  "
          "CPU s/call  samples/s\n");
    }
    for (const MetricRow& r : bench_metric(input)) {
      const double queries = 2.0 * static_cast<double>(r.samples + input.positions.size());
      j["metric"].push_back({{"samples", r.samples},
                             {"psnr_min", r.psnr_min},
                             {"psnr_max", r.psnr_max},
                             {"cpu_seconds", r.cpu_seconds},
                             {"queries_per_second", queries / r.cpu_seconds}});
      if (!args.json) {
        std::printf("  %36zu  [%.3f, %.3f]  %.3f  %9.3f  %9.0f\n", r.samples, r.psnr_min,
                    r.psnr_max, r.psnr_max - r.psnr_min, r.cpu_seconds, queries / r.cpu_seconds);
      }
    }
  }
  if (args.json) std::cout << j.dump(2) << "\n";
  return 0;
}

void setup_bench(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Encode time per stage, decode throughput per level, peak memory, Figure 2 ratio");
  cmd->add_option("mesh", args->mesh, "Input mesh")->required();
  cmd->add_option("--levels", args->levels, "Refinement levels J")
      ->check(CLI::Range(0, 8))
      ->capture_default_str();
  cmd->add_option("--step", args->step, "Quantization step (relative to the bbox diagonal)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--repeat", args->repeat, "Decode repetitions (median)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--param-sizes", args->param_sizes, "Figure 2 patch sizes (vertices)")
      ->delimiter(',');
  cmd->add_flag("--json", args->json, "JSON output");
  cmd->add_flag("--metric", args->metric, "Also measure the distance metric's cost and stability");
  cmd->add_flag("--no-param", args->no_param, "Skip the Figure 2 ratio");
  cmd->callback([args] { exit_code() = run_bench(*args); });
}

}  // namespace

SEMIWAVE_REGISTER_COMMAND("bench", setup_bench);

}  // namespace semiwave::cli
