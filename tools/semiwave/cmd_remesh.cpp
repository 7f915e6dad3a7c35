// semiwave remesh IN OUT --levels J [--geometric G] [--base-faces N] [--json]
// Builds the base domain, resamples the surface into a semi-regular mesh with subdivision
// connectivity and writes level J; reports per-level distance to the input and triangle quality,
// and the coverage of the finest level per base face (remesh_quality.h: the one-sided distance
// from each chart's input surface to the remesh, the chart's stretch, the area ratio).
#include <chrono>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "codec/common/semi_regular.h"
#include "codec/encoder/base_domain/base_domain.h"
#include "codec/encoder/base_domain/component_domains.h"
#include "codec/encoder/base_domain/surface_locator.h"
#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/mesh/mesh_repair.h"
#include "codec/encoder/metric/surface_distance.h"
#include "codec/encoder/remesh/remesh.h"
#include "codec/encoder/remesh/remesh_quality.h"
#include "codec/encoder/stream/encode_mesh.h"
#include "tools/semiwave/command.h"
#include "tools/semiwave/fidelity_options.h"

namespace semiwave::cli {
namespace {

struct RemeshArgs {
  std::string input, output;
  int levels = 4;
  int geometric = 0;
  int stretch_iterations = 0;
  double stretch_threshold = 0;
  int base_faces = 0;
  FidelityOptions fidelity = stream::default_fidelity();  // the encoder's domain by default
  size_t samples = 100000;
  bool json = false;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int run_remesh(const RemeshArgs& args) {
  auto t0 = std::chrono::steady_clock::now();
  Result<TriMesh> input = read_mesh_for_codec(args.input);
  if (!input.is_ok()) return report_error(input.status());
  const double read_seconds = seconds_since(t0);

  BaseDomainOptions base_options;
  base_options.target_base_faces = args.base_faces;
  base_options.fidelity = args.fidelity;
  Result<BaseDomain> domain = build_base_domain_for_any_mesh(input.value(), base_options);
  if (!domain.is_ok()) return report_error(domain.status());
  const BaseDomain& d = domain.value();

  t0 = std::chrono::steady_clock::now();
  const SurfaceLocator locator(d);
  const double locator_seconds = seconds_since(t0);
  auto hierarchy = SemiRegularHierarchy::build(static_cast<uint32_t>(d.base.positions.size()),
                                               d.base.triangles, args.levels);
  if (!hierarchy.is_ok()) return report_error(hierarchy.status());
  RemeshOptions options;
  options.geometric_levels = args.geometric;
  options.stretch_iterations = args.stretch_iterations;
  options.stretch_threshold = args.stretch_threshold;
  t0 = std::chrono::steady_clock::now();
  Result<Remesh> remeshed =
      remesh(d, locator, hierarchy.value(), identity_face_map(d.base.triangles.size()), options);
  if (!remeshed.is_ok()) return report_error(remeshed.status());
  const double resample_seconds = seconds_since(t0);

  const TriMesh finest = remesh_level(remeshed.value(), hierarchy.value(), args.levels);
  Status written = write_mesh(args.output, finest);
  if (!written.is_ok()) return report_error(written);

  DistanceOptions distance_options;
  distance_options.samples = args.samples;
  const SurfaceDistanceReference reference(input.value(), distance_options);
  nlohmann::json levels = nlohmann::json::array();
  for (int j = 0; j <= args.levels; ++j) {
    const TriMesh level = remesh_level(remeshed.value(), hierarchy.value(), j);
    const SurfaceDistance distance = reference.measure(level);
    const TriangleQuality quality = triangle_quality(level);
    levels.push_back({{"level", j},
                      {"vertices", level.positions.size()},
                      {"faces", level.triangles.size()},
                      {"rms", distance.rms},
                      {"hausdorff", distance.hausdorff},
                      {"psnr", distance.psnr},
                      {"min_angle_p05", quality.min_angle_p05_degrees},
                      {"min_angle", quality.min_angle_degrees},
                      {"edge_length_cv", quality.edge_length_cv},
                      {"seconds", remeshed.value().level_seconds[j]}});
  }
  // Coverage of the finest level per base face: every chart vertex plus `samples` area-uniform
  // points over the charts, measured against the whole finest remesh.
  t0 = std::chrono::steady_clock::now();
  const CoverageSamples coverage_samples = sample_charts(d.charts, args.samples);
  const std::vector<double> sample_distances = point_distances(finest, coverage_samples.points);
  const double diagonal = bounding_box(input.value().positions).diagonal();
  const RemeshCoverage coverage =
      remesh_coverage(d.charts, coverage_samples, sample_distances, diagonal, surface_area(finest));
  const double coverage_seconds = seconds_since(t0);
  auto quantile_json = [](const Quantiles& q) {
    return nlohmann::json{{"p50", q.p50}, {"p90", q.p90}, {"p99", q.p99}, {"max", q.max}};
  };
  const std::vector<FaceCoverage> worst = coverage.worst(10);
  nlohmann::json worst_json = nlohmann::json::array();
  for (const FaceCoverage& c : worst) {
    const Triangle& t = d.base.triangles[c.face];
    worst_json.push_back({{"face", c.face},
                          {"corners", {t[0], t[1], t[2]}},
                          {"max", c.max},
                          {"rms", c.rms},
                          {"stretch_l2", c.stretch.l2},
                          {"stretch_linf", c.stretch.linf},
                          {"stretch_linf_p95", c.stretch.linf_p95},
                          {"area_share", c.area_share},
                          {"worst_point", {c.worst_point.x, c.worst_point.y, c.worst_point.z}}});
  }
  const nlohmann::json coverage_json = {
      {"level", args.levels},
      {"samples", coverage.samples},
      {"max", coverage.max},
      {"rms", coverage.rms},
      {"input_area", coverage.input_area},
      {"remesh_area", coverage.remesh_area},
      {"area_ratio", coverage.area_ratio},
      {"face_max", quantile_json(coverage.face_max)},
      {"face_rms", quantile_json(coverage.face_rms)},
      {"stretch_l2", quantile_json(coverage.stretch_l2)},
      {"stretch_linf", quantile_json(coverage.stretch_linf)},
      {"stretch_linf_p95", quantile_json(coverage.stretch_linf_p95)},
      {"area_share", quantile_json(coverage.area_share)},
      {"correlation_with_face_max",
       {{"stretch_l2", {{"pearson", coverage.pearson_l2}, {"spearman", coverage.spearman_l2}}},
        {"stretch_linf",
         {{"pearson", coverage.pearson_linf}, {"spearman", coverage.spearman_linf}}},
        {"stretch_linf_p95",
         {{"pearson", coverage.pearson_linf_p95}, {"spearman", coverage.spearman_linf_p95}}},
        {"area_share",
         {{"pearson", coverage.pearson_area}, {"spearman", coverage.spearman_area}}}}},
      {"worst_faces", worst_json}};
  const nlohmann::json seconds = {{"read", read_seconds},
                                  {"tiling", d.seconds.tiling},
                                  {"curves", d.seconds.curves},
                                  {"straightening", d.seconds.straightening},
                                  {"parameterization", d.seconds.parameterization},
                                  {"locator", locator_seconds},
                                  {"resampling", resample_seconds},
                                  {"coverage", coverage_seconds}};
  if (args.json) {
    std::cout << nlohmann::json{{"input", args.input},
                                {"output", args.output},
                                {"base_vertices", d.base.positions.size()},
                                {"base_faces", d.base.triangles.size()},
                                {"fidelity_rounds", d.stats.fidelity_rounds},
                                {"fidelity_sites", d.stats.fidelity_sites},
                                {"geometric_levels", args.geometric},
                                {"stretch_iterations", args.stretch_iterations},
                                {"subcharts", remeshed.value().subcharts},
                                {"affine_fallbacks", remeshed.value().affine_fallbacks},
                                {"levels", levels},
                                {"coverage", coverage_json},
                                {"seconds", seconds}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << "base mesh: " << d.base.positions.size() << " vertices, "
              << d.base.triangles.size() << " faces; levels 1.." << args.geometric
              << " geometric, the rest parametric\n";
    std::cout << "level    faces        rms   hausdorff   PSNR(dB)  minangle_p05  edge_cv\n";
    for (const auto& l : levels) {
      std::printf("%5d %8zu %10.3g %10.3g %9.2f %12.1f %9.3f\n", l["level"].get<int>(),
                  l["faces"].get<size_t>(), l["rms"].get<double>(), l["hausdorff"].get<double>(),
                  l["psnr"].get<double>(), l["min_angle_p05"].get<double>(),
                  l["edge_length_cv"].get<double>());
    }
    std::printf(
        "coverage (level %d, input -> remesh, %% of diagonal): max %.3f rms %.4f; per face max "
        "p50 %.3f p90 %.3f; area ratio %.4f; stretch L2 p50 %.3f p90 %.3f max %.3f; "
        "corr(L2, face max) %.2f (rank %.2f); worst face %u: max %.3f, L2 %.3f, Linf %.3f (p95 "
        "%.3f)\n",
        args.levels, 100 * coverage.max, 100 * coverage.rms, 100 * coverage.face_max.p50,
        100 * coverage.face_max.p90, coverage.area_ratio, coverage.stretch_l2.p50,
        coverage.stretch_l2.p90, coverage.stretch_l2.max, coverage.pearson_l2, coverage.spearman_l2,
        worst.empty() ? 0u : worst[0].face, worst.empty() ? 0.0 : 100 * worst[0].max,
        worst.empty() ? 0.0 : worst[0].stretch.l2, worst.empty() ? 0.0 : worst[0].stretch.linf,
        worst.empty() ? 0.0 : worst[0].stretch.linf_p95);
    std::cout << "seconds: " << seconds.dump() << "\nwrote " << args.output << "\n";
  }
  return 0;
}

void setup_remesh(CLI::App& app) {
  auto args = std::make_shared<RemeshArgs>();
  CLI::App* sub = app.add_subcommand(
      "remesh", "Resample a mesh into a semi-regular mesh with subdivision connectivity");
  sub->add_option("IN", args->input, "Input mesh (OBJ, PLY, OFF, STL)")->required();
  sub->add_option("OUT", args->output, "Output mesh: the finest level")->required();
  sub->add_option("--levels,-J", args->levels, "Subdivision levels J")
      ->check(CLI::Range(0, 8))
      ->capture_default_str();
  sub->add_option("--stretch-iterations", args->stretch_iterations,
                  "Re-weighted solves relaxing the geometric levels' maps towards least stretch")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--stretch-threshold", args->stretch_threshold,
                  "Relax only maps whose scale-free L2 stretch exceeds this")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--geometric,-G", args->geometric,
                  "Levels sampled geometrically (arclength midpoints) before parametric")
      ->check(CLI::Range(0, 8))
      ->capture_default_str();
  add_fidelity_options(sub, &args->fidelity);
  sub->add_option("--base-faces", args->base_faces, "Target base face count (0: automatic)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--samples", args->samples, "Distance samples per surface")
      ->capture_default_str();
  sub->add_flag("--json", args->json, "Print one JSON object");
  sub->callback([args] { exit_code() = run_remesh(*args); });
}

}  // namespace

SEMIWAVE_REGISTER_COMMAND("remesh", setup_remesh);

}  // namespace semiwave::cli
