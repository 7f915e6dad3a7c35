// `semiwave rd MESH... [--out DIR] [--json]`: the rate-distortion suite (issue #8).
// Runs the baselines (Draco alone, simplify + Draco, Draco LOD chain) and, when built in,
// Semiwave on each mesh; writes DIR/rd.csv, one plot per mesh (DIR/<mesh>.svg via gnuplot),
// and prints a summary: at 0.5, 1, 2, 4, 8, 16 bpv each family's best PSNR at or under the rate,
// the Hausdorff distance of Semiwave's point there, and Semiwave's best point (its finest level).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/mesh/mesh_repair.h"
#include "codec/encoder/rd/rd_codec.h"
#include "codec/encoder/rd/rd_suite.h"
#include "tools/semiwave/command.h"
#include "tools/semiwave/fidelity_options.h"
#include "tools/semiwave/rd_semiwave_codec.h"

namespace semiwave::cli {
namespace {

struct RdArgs {
  std::vector<std::string> meshes;
  FidelityOptions fidelity = stream::default_fidelity();
  std::string out = "rd-out";
  bool json = false;
  // 50k metric samples per surface: PSNR within +-0.03 dB across seeds on bunny00 and cow
  // (semiwave bench --metric), a quarter of the cost of the metric's 200k default.
  size_t samples = 50000;
  std::string simplifier = "openmesh";
  bool no_plot = false;
  bool no_semiwave = false;
  int levels = stream::kAutomaticLevels;
  int base_faces = 0;  // 0: the encoder's automatic choice
  int base_bits = 0;   // 0: the encoder's default
  int coarse_base_bits = stream::kDefaultCoarseBaseBits;
  int geometric = stream::kDefaultGeometricLevels;
  int stretch_iterations = stream::kDefaultStretchIterations;
  double stretch_threshold = stream::kDefaultStretchThreshold;
  double tangent_ratio = 0;  // 0: the encoder's recommended ratio
  bool no_predicted = false;
  std::vector<std::string> codecs = {"draco", "simplify", "lod", "semiwave"};
  std::vector<double> steps;             // empty: SemiwaveRdOptions' default sweep
  double layers_step = 1.0 / 8192;       // the one format 2.0 stream of "semiwave-layers"
  std::string plane_gains = "measured";  // its units' order (LayeredOptions)
  double chunk_growth = stream::LayeredOptions{}.chunk_growth;
  double chunk_cap = stream::LayeredOptions{}.chunk_cap;
  double split_share = stream::LayeredOptions{}.split_share;
  std::vector<int> draco_bits = {6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
  std::vector<int> simplify_bits = {8, 9, 10, 11, 12, 13, 14};
  std::vector<int> fractions = {64, 32, 16, 8, 4, 2, 1};  // denominators
};

nlohmann::json number(double x) {
  if (std::isfinite(x)) return x;
  return x > 0 ? "inf" : (x < 0 ? "-inf" : "nan");
}

// Issue #16's goal: the one format 2.0 stream against the upper envelope of the separate
// "semiwave" streams (all their points: levels and predictions), both as the best PSNR at or
// under each rate, on a grid of 8 rates per octave from 0.5 to 8 bpv, where both have a point.
std::string layers_gap_table(const std::string& name, const std::vector<rd::RdPoint>& points,
                             size_t input_vertices) {
  const auto one = rd::select_codec(points, "semiwave-layers");
  const auto separate = rd::select_codec(points, "semiwave");
  // A prefix is reported once per level it can show: its best view, in byte order.
  std::map<uint64_t, rd::RdPoint> prefixes;
  for (const rd::RdPoint& p : one) {
    auto [it, inserted] = prefixes.emplace(p.bytes, p);
    if (!inserted && p.psnr > it->second.psnr) it->second = p;
  }
  std::ostringstream out;
  out << name << ": one 2.0 stream (" << (prefixes.empty() ? 0 : prefixes.size() - 1)
      << " refinement points) minus the envelope of separate encodes, dB\n";
  double worst = std::numeric_limits<double>::infinity(), worst_rate = 0;
  char line[160];
  for (int i = 0; i <= 32; ++i) {
    const double r = 0.5 * std::pow(2.0, i / 8.0);
    const double a = rd::best_psnr_at(one, r), b = rd::best_psnr_at(separate, r);
    if (!std::isfinite(a) || !std::isfinite(b)) continue;
    if (a - b < worst) worst = a - b, worst_rate = r;
    if (i % 8 == 0) {
      std::snprintf(line, sizeof line, "  %5.2f bpv: %7.2f (one %.2f, separate %.2f)\n", r, a - b,
                    a, b);
      out << line;
    }
  }
  // At the stream's own refinement points (the rate of each prefix) rather than on the grid,
  // where the gap also holds the stair between two points.
  double worst_point = std::numeric_limits<double>::infinity(), worst_point_rate = 0;
  for (const auto& [bytes, p] : prefixes) {
    const double b = rd::best_psnr_at(separate, p.bpv);
    if (p.bpv < 0.5 || p.bpv > 8 || !std::isfinite(b)) continue;
    if (p.psnr - b < worst_point) worst_point = p.psnr - b, worst_point_rate = p.bpv;
  }
  std::snprintf(line, sizeof line, "  at its own points in 0.5..8 bpv: worst %.2f dB at %.2f bpv\n",
                worst_point, worst_point_rate);
  out << line;
  uint64_t widest = 0, previous = 0;
  for (const auto& [bytes, p] : prefixes) {
    if (previous > 0) widest = std::max(widest, bytes - previous);
    previous = bytes;
  }
  std::snprintf(line, sizeof line,
                "  worst %.2f dB at %.2f bpv; widest gap between points %.1f%% of the stream "
                "(%zu input vertices)\n",
                worst, worst_rate,
                prefixes.empty() ? 0.0 : 100.0 * widest / prefixes.rbegin()->first, input_vertices);
  out << line;
  return out.str();
}

std::string mesh_stem(const std::string& path) {
  return std::filesystem::path(path).stem().string();
}

int run_rd_command(const RdArgs& args) {
  std::error_code ec;
  std::filesystem::create_directories(args.out, ec);
  if (ec) {
    return report_error(
        Status(StatusCode::kIoError, "cannot create " + args.out + ": " + ec.message()));
  }
  std::vector<rd::Simplifier> simplifiers;
  if (args.simplifier == "meshopt" || args.simplifier == "both") {
    simplifiers.push_back(rd::Simplifier::kMeshoptimizer);
  }
  if (args.simplifier == "openmesh" || args.simplifier == "both") {
    simplifiers.push_back(rd::Simplifier::kOpenMeshQuadric);
  }
  auto wanted = [&](const char* codec) {
    return std::find(args.codecs.begin(), args.codecs.end(), codec) != args.codecs.end();
  };
  std::vector<std::unique_ptr<rd::RdCodec>> owned;
  if (wanted("draco")) owned.push_back(rd::make_draco_codec(args.draco_bits));
  if (wanted("simplify")) {
    for (rd::Simplifier s : simplifiers) {
      owned.push_back(rd::make_simplify_draco_codec(s, args.fractions, args.simplify_bits));
    }
  }
  if (wanted("lod")) {
    for (rd::Simplifier s : simplifiers) owned.push_back(rd::make_draco_lod_codec(s));
  }
  if (wanted("semiwave") && !args.no_semiwave) {
    SemiwaveRdOptions semiwave;
    semiwave.stream.levels = args.levels;
    semiwave.base_faces = args.base_faces;
    if (args.base_bits > 0) semiwave.base_coder.quantization_bits = args.base_bits;
    semiwave.geometric_levels = args.geometric;
    semiwave.stretch_iterations = args.stretch_iterations;
    semiwave.fidelity = args.fidelity;
    semiwave.stretch_threshold = args.stretch_threshold;
    semiwave.tangent_ratio = args.tangent_ratio;
    semiwave.predicted = !args.no_predicted;
    if (!args.steps.empty()) semiwave.steps = args.steps;
    owned.push_back(make_semiwave_codec(semiwave));
  }
  if (wanted("semiwave-layers") && !args.no_semiwave) {
    SemiwaveRdOptions layers;
    layers.stream.levels = args.levels;
    layers.base_faces = args.base_faces;
    layers.fidelity = args.fidelity;
    layers.tangent_ratio = args.tangent_ratio;
    layers.steps = {args.layers_step};
    layers.stream.writer.layered.measured_plane_gains = args.plane_gains == "measured";
    layers.stream.writer.layered.chunk_growth = args.chunk_growth;
    layers.stream.writer.layered.chunk_cap = args.chunk_cap;
    layers.stream.writer.layered.split_share = args.split_share;
    if (args.base_bits > 0) layers.base_coder.quantization_bits = args.base_bits;
    layers.coarse_base_bits = args.coarse_base_bits;
    owned.push_back(make_semiwave_layers_codec(layers));
  }
  std::vector<const rd::RdCodec*> codecs;
  codecs.reserve(owned.size());
  for (const auto& c : owned) codecs.push_back(c.get());
  const std::vector<std::string> families = {"draco", "simplify+draco", "draco-lod", "semiwave"};

  DistanceOptions metric;
  metric.samples = args.samples;
  const std::string csv = args.out + "/rd.csv";
  nlohmann::json report = nlohmann::json::array();
  bool first = true;
  for (const std::string& path : args.meshes) {
    auto mesh = read_mesh_for_codec(path);
    if (!mesh.is_ok()) return report_error(mesh.status());
    const std::string name = mesh_stem(path);
    auto points = rd::run_rd(name, mesh.value(), codecs, metric);
    if (!points.is_ok()) return report_error(points.status());
    const Status written = rd::write_csv(csv, points.value(), !first);
    if (!written.is_ok()) return report_error(written);
    first = false;
    std::string plot;
    if (!args.no_plot) {
      auto script = rd::write_plot(args.out + "/" + name, name, points.value());
      if (!script.is_ok()) return report_error(script.status());
      const std::string command = "cd '" + args.out + "' && gnuplot '" + name + ".gp' 2>/dev/null";
      if (std::system(command.c_str()) == 0) plot = args.out + "/" + name + ".svg";
    }
    const std::string table = rd::summary_table(name, points.value(), families, "semiwave");
    if (args.json) {
      nlohmann::json rows = nlohmann::json::array();
      for (const rd::RdPoint& p : points.value()) {
        rows.push_back({{"codec", p.codec},
                        {"setting", p.setting},
                        {"level", p.level},
                        {"bytes", p.bytes},
                        {"bpv", p.bpv},
                        {"rms", number(p.rms)},
                        {"hausdorff", number(p.hausdorff)},
                        {"psnr", number(p.psnr)},
                        {"decode_seconds", p.decode_seconds},
                        {"decoded_vertices", p.decoded_vertices}});
      }
      nlohmann::json summary = nlohmann::json::array();
      for (double r : rd::default_summary_rates()) {
        nlohmann::json at = {{"bpv", r}};
        for (const std::string& f : families) {
          at[f] = number(rd::best_psnr_at(rd::select_codec(points.value(), f), r));
        }
        std::vector<rd::RdPoint> affordable;
        for (const rd::RdPoint& p : rd::select_codec(points.value(), "semiwave")) {
          if (p.bpv <= r) affordable.push_back(p);
        }
        if (!affordable.empty()) {
          at["semiwave_hausdorff"] = number(rd::best_point(affordable).hausdorff);
        }
        summary.push_back(at);
      }
      report.push_back({{"mesh", name},
                        {"vertices", mesh.value().positions.size()},
                        {"points", rows},
                        {"summary", summary},
                        {"plot", plot}});
    } else {
      std::cout << table << (plot.empty() ? "" : "plot: " + plot + "\n") << "\n";
      if (!rd::select_codec(points.value(), "semiwave-layers").empty()) {
        std::cout << layers_gap_table(name, points.value(), mesh.value().positions.size()) << "\n";
      }
    }
  }
  if (args.json) {
    std::cout << report.dump(2) << "\n";
  } else {
    std::cout << "csv: " << csv << "\n";
  }
  return 0;
}

void setup_rd(CLI::App& app) {
  auto args = std::make_shared<RdArgs>();
  CLI::App* cmd = app.add_subcommand(
      "rd", "Rate-distortion suite: Semiwave against Draco, simplify+Draco and Draco LOD chains");
  cmd->add_option("meshes", args->meshes, "Input meshes (OBJ, OFF, PLY, STL)")->required();
  cmd->add_option("--out", args->out, "Output folder for rd.csv and the plots")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "Print every point and the summary as JSON");
  cmd->add_option("--samples", args->samples, "Metric samples per surface")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--simplifier", args->simplifier,
                  "Simplifier for the simplify+Draco and LOD baselines")
      ->check(CLI::IsMember({"meshopt", "openmesh", "both"}))
      ->capture_default_str();
  cmd->add_flag("--no-plot", args->no_plot, "Do not write or render plots");
  cmd->add_flag("--no-semiwave", args->no_semiwave, "Baselines only");
  cmd->add_flag("--no-predicted", args->no_predicted,
                "Semiwave: do not also report each prefix's prediction of level J");
  cmd->add_option("--codecs", args->codecs, "Codecs to run (default: all)")
      ->delimiter(',')
      ->check(CLI::IsMember({"draco", "simplify", "lod", "semiwave", "semiwave-layers"}));
  cmd->add_option("--levels", args->levels,
                  "Semiwave refinement levels J (-1: the encoder's choice per mesh)")
      ->check(CLI::Range(-1, 8))
      ->capture_default_str();
  cmd->add_option("--base-faces", args->base_faces, "Semiwave target base faces (0: automatic)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--base-bits", args->base_bits,
                  "Semiwave: Draco position bits of the base mesh (0: from each step)")
      ->check(CLI::Range(0, stream::kMaxBaseQuantizationBits));
  cmd->add_option("--coarse-base-bits", args->coarse_base_bits,
                  "semiwave-layers: Draco bits of the base, refined by base units to the step's "
                  "(0: no base units)")
      ->check(CLI::Range(0, stream::kMaxBaseQuantizationBits))
      ->capture_default_str();
  cmd->add_option("--geometric", args->geometric, "Semiwave: levels sampled geometrically")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  add_fidelity_options(cmd, &args->fidelity);
  cmd->add_option("--stretch-threshold", args->stretch_threshold,
                  "Semiwave: relax only maps whose scale-free L2 stretch exceeds this")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--stretch-iterations", args->stretch_iterations,
                  "Semiwave: stretch relaxation of the geometric levels' maps (0: none)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--tangent-ratio", args->tangent_ratio,
                  "Semiwave: tangential / normal step (0: the encoder's recommended ratio)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--draco-bits", args->draco_bits, "Draco alone: quantization bits")
      ->delimiter(',')
      ->check(CLI::Range(1, 30));
  cmd->add_option("--simplify-bits", args->simplify_bits, "simplify+Draco: quantization bits")
      ->delimiter(',')
      ->check(CLI::Range(1, 30));
  cmd->add_option("--fractions", args->fractions,
                  "simplify+Draco: vertex fractions as denominators (64 = 1/64, 1 = all)")
      ->delimiter(',')
      ->check(CLI::Range(1, 1 << 20));
  cmd->add_option("--layers-step", args->layers_step,
                  "step of the one format 2.0 stream of codec semiwave-layers")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--chunk-cap", args->chunk_cap,
                  "semiwave-layers: a chunk closes at this fraction of the whole stream, and "
                  "larger units split into face ranges")
      ->check(CLI::Range(0.001, 1.0))
      ->capture_default_str();
  cmd->add_option("--split-share", args->split_share,
                  "semiwave-layers: a unit of more than this many chunk shares goes in parts "
                  "that continue each other's models (0: never)")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  cmd->add_option("--chunk-growth", args->chunk_growth,
                  "semiwave-layers: a chunk closes at this fraction of the bytes before it")
      ->check(CLI::Range(0.001, 1.0))
      ->capture_default_str();
  cmd->add_option("--plane-gains", args->plane_gains,
                  "semiwave-layers: order units by each plane's distortion decrease measured by "
                  "synthesis, or by the linear estimate from the levels' basis energy")
      ->check(CLI::IsMember({"measured", "linear"}))
      ->capture_default_str();
  cmd->add_option("--steps", args->steps,
                  "Semiwave quantization steps (relative to the bbox diagonal), one stream each")
      ->delimiter(',');
  cmd->callback([args] { exit_code() = run_rd_command(*args); });
}

}  // namespace

SEMIWAVE_REGISTER_COMMAND("rd", setup_rd);

}  // namespace semiwave::cli
