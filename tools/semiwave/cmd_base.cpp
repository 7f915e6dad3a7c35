// `semiwave base IN BASE_OUT [--base-faces N] [--param ...] [--patches PATCHES_OUT] [--json]`:
// builds the base domain of a mesh and writes its base mesh; --patches writes the input with one
// colour per base face (PLY) to look at the tiling.
#include <array>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "codec/encoder/base_domain/base_domain.h"
#include "codec/encoder/base_domain/component_domains.h"
#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/mesh/mesh_repair.h"
#include "codec/encoder/tiling/surface_topology.h"
#include "tools/semiwave/command.h"
#include "tools/semiwave/domain_report.h"

namespace semiwave::cli {
namespace {

struct BaseArgs {
  std::string input, output, patches, param = "shape-preserving";
  int base_faces = 0;
  int straightening_passes = 1;
  uint32_t seed = 1;
  bool json = false;
};

param::Weights weights_from_name(const std::string& name) {
  if (name == "harmonic") return param::Weights::kHarmonic;
  if (name == "mean-value") return param::Weights::kMeanValue;
  return param::Weights::kShapePreserving;
}

// A well-spread colour per index (golden-ratio hues), bright enough to see shading.
std::array<uint8_t, 3> face_color(uint32_t i) {
  const double h = std::fmod(i * 0.618033988749895, 1.0) * 6.0;
  const double s = 0.55 + 0.35 * ((i * 7919u) % 3) / 2.0, v = 0.95;
  const int k = static_cast<int>(h);
  const double f = h - k, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (k % 6) {
    case 0:
      r = v, g = t, b = p;
      break;
    case 1:
      r = q, g = v, b = p;
      break;
    case 2:
      r = p, g = v, b = t;
      break;
    case 3:
      r = p, g = q, b = v;
      break;
    case 4:
      r = t, g = p, b = v;
      break;
    default:
      r = v, g = p, b = q;
      break;
  }
  return {static_cast<uint8_t>(255 * r), static_cast<uint8_t>(255 * g),
          static_cast<uint8_t>(255 * b)};
}

int run_base(const BaseArgs& args) {
  auto input = read_mesh_for_codec(args.input);
  if (!input.is_ok()) return report_error(input.status());
  BaseDomainOptions options;
  options.target_base_faces = args.base_faces;
  options.weights = weights_from_name(args.param);
  options.straightening_passes = args.straightening_passes;
  options.tiling.seed = args.seed;
  auto domain = build_base_domain_for_any_mesh(input.value(), options);
  if (!domain.is_ok()) return report_error(domain.status());
  const BaseDomain& d = domain.value();
  Status written = write_mesh(args.output, d.base);
  if (!written.is_ok()) return report_error(written);
  if (!args.patches.empty()) {
    std::vector<std::array<uint8_t, 3>> colors;
    colors.reserve(d.vertex_map.size());
    for (const DomainPoint& p : d.vertex_map) colors.push_back(face_color(p.face));
    written = write_mesh(args.patches, input.value(), &colors);
    if (!written.is_ok()) return report_error(written);
  }
  auto topology = surface_topology(d.base.vertex_count(), d.base.triangles);
  if (!topology.is_ok()) return report_error(topology.status());
  const SurfaceTopology& t = topology.value();
  if (args.json) {
    nlohmann::json j = {{"input_vertices", input.value().vertex_count()},
                        {"input_faces", input.value().face_count()},
                        {"base_vertices", d.base.vertex_count()},
                        {"base_faces", d.base.face_count()},
                        {"genus", t.genus},
                        {"boundary_loops", t.boundary_loops},
                        {"components", t.components},
                        {"param", args.param},
                        {"cut_vertices", d.stats.cut_vertices},
                        {"straightened_edges", d.stats.straightened_edges},
                        {"straightening_skipped", d.stats.straightening_skipped},
                        {"flipped_edges", d.stats.flipped_edges},
                        {"flips_skipped", d.stats.flips_skipped},
                        {"param_fallbacks", d.stats.param_fallbacks},
                        {"moved_sites", d.stats.moved_sites},
                        {"components_detail", domain_components_json(d.components)},
                        {"seconds",
                         {{"tiling", d.seconds.tiling},
                          {"curves", d.seconds.curves},
                          {"straightening", d.seconds.straightening},
                          {"parameterization", d.seconds.parameterization}}}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "base mesh: " << d.base.vertex_count() << " vertices, " << d.base.face_count()
              << " faces (genus " << t.genus << ", " << t.boundary_loops << " boundary loops, "
              << t.components << " components)\n"
              << "seconds: tiling " << d.seconds.tiling << ", curves " << d.seconds.curves
              << ", straightening " << d.seconds.straightening << ", parameterization "
              << d.seconds.parameterization << "\n";
    const std::string paths = domain_components_summary(d.components);
    if (!paths.empty()) std::cout << paths << "\n";
  }
  return 0;
}

void setup_base(CLI::App& app) {
  auto args = std::make_shared<BaseArgs>();
  CLI::App* cmd = app.add_subcommand(
      "base", "Build the base domain (Voronoi tiling, straightened base edges, patch charts)");
  cmd->add_option("input", args->input, "Input mesh (OBJ, OFF, PLY, STL)")->required();
  cmd->add_option("base_out", args->output, "Base mesh output (OBJ, OFF, PLY, STL)")->required();
  cmd->add_option("--base-faces", args->base_faces, "Target base face count (0 = automatic)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--param", args->param, "Patch parameterization weights")
      ->check(CLI::IsMember({"shape-preserving", "harmonic", "mean-value"}))
      ->capture_default_str();
  cmd->add_option("--straightening-passes", args->straightening_passes, "Edge straightening passes")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Tiling seed (picks the first site of each component)")
      ->capture_default_str();
  cmd->add_option("--patches", args->patches, "Also write the input coloured by base face (PLY)");
  cmd->add_flag("--json", args->json, "Print counts, topology and seconds per stage as JSON");
  cmd->callback([args] { exit_code() = run_base(*args); });
}

}  // namespace

SEMIWAVE_REGISTER_COMMAND("base", setup_base);

}  // namespace semiwave::cli
