// `semiwave bench-level0 [MESH...] [--samples N] [--json] [base domain options]`: the
// encoder's level 0 against OpenMesh's quadric decimation of the input to the same vertex count
// (issue 13: "level 0 within 1 dB of the decimation"), and against the decimation's triangles
// over the base's own vertices (the base's sites locked), which separates the choice of
// vertices from the choice of triangles. Level 0 is the base domain's base mesh at full
// precision (no Draco quantization: the geometry, not the coding). PSNR per the project's
// metric (surface_distance.h), 20 log10(diagonal / RMS). The base domain options are encode's
// (--flip-passes, --decimation-spacing, ...), so that a variant's level 0 can be measured.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "codec/encoder/mesh/mesh_repair.h"
#include "codec/encoder/metric/surface_distance.h"
#include "codec/encoder/rd/simplify.h"
#include "codec/encoder/stream/encode_mesh.h"
#include "tools/semiwave/command.h"
#include "tools/semiwave/dev_meshes.h"
#include "tools/semiwave/fidelity_options.h"

namespace semiwave::cli {
namespace {

struct BenchLevel0Args {
  std::vector<std::string> meshes;
  size_t samples = 50000;
  bool json = false;
  FidelityOptions fidelity = stream::default_fidelity();  // the encoder's unless overridden
};

struct Level0Row {
  std::string mesh;
  size_t base_vertices = 0, base_faces = 0, decimated_faces = 0;
  double level0 = 0, same_vertices = 0, decimated = 0;  // PSNR, dB
};

Result<Level0Row> measure(const std::string& path, const FidelityOptions& fidelity,
                          const DistanceOptions& metric) {
  Result<TriMesh> input = read_mesh_for_codec(path);
  if (!input.is_ok()) return input.status();
  stream::EncodeMeshOptions options;  // the encoder's defaults but for the base domain's options
  options.fidelity = fidelity;
  Result<BaseDomain> domain = stream::build_encoder_domain(input.value(), options);
  if (!domain.is_ok()) return domain.status();
  const TriMesh& base = domain.value().base;
  std::vector<uint32_t> sites;
  for (uint32_t v : domain.value().site_vertex) {
    if (v != kNoInputVertex) sites.push_back(v);
  }
  Result<TriMesh> same = rd::simplify_keeping(input.value(), sites);
  if (!same.is_ok()) return same.status();
  Result<TriMesh> free =
      rd::simplify(input.value(), base.positions.size(), rd::Simplifier::kOpenMeshQuadric);
  if (!free.is_ok()) return free.status();
  Level0Row row;
  row.mesh = path.substr(path.find_last_of('/') + 1);
  row.base_vertices = base.positions.size();
  row.base_faces = base.triangles.size();
  row.decimated_faces = free.value().triangles.size();
  row.level0 = surface_distance(input.value(), base, metric).psnr;
  row.same_vertices = surface_distance(input.value(), same.value(), metric).psnr;
  row.decimated = surface_distance(input.value(), free.value(), metric).psnr;
  return row;
}

int run_bench_level0(const BenchLevel0Args& a) {
  DistanceOptions metric;
  metric.samples = a.samples;
  nlohmann::json rows = nlohmann::json::array();
  if (!a.json) {
    std::printf("%-24s %6s %6s %9s %14s %10s %7s\n", "mesh", "verts", "faces", "level 0",
                "same vertices", "decimated", "gap");
  }
  for (const std::string& path : a.meshes.empty() ? dev_mesh_paths() : a.meshes) {
    Result<Level0Row> r = measure(path, a.fidelity, metric);
    if (!r.is_ok()) return report_error(r.status());
    const Level0Row& row = r.value();
    if (a.json) {
      rows.push_back({{"mesh", row.mesh},
                      {"base_vertices", row.base_vertices},
                      {"base_faces", row.base_faces},
                      {"decimated_faces", row.decimated_faces},
                      {"level0_psnr", row.level0},
                      {"same_vertices_psnr", row.same_vertices},
                      {"decimated_psnr", row.decimated}});
    } else {
      std::printf("%-24s %6zu %6zu %9.2f %14.2f %10.2f %+7.2f\n", row.mesh.c_str(),
                  row.base_vertices, row.base_faces, row.level0, row.same_vertices, row.decimated,
                  row.level0 - row.decimated);
      std::fflush(stdout);
    }
  }
  if (a.json) std::cout << rows.dump(2) << "\n";
  return 0;
}

void setup_bench_level0(CLI::App& app) {
  auto a = std::make_shared<BenchLevel0Args>();
  CLI::App* cmd = app.add_subcommand(
      "bench-level0",
      "Level 0 (the encoder's base mesh, unquantized) against OpenMesh quadric decimation to the "
      "same vertex count, and against the decimation's triangles over the base's vertices");
  cmd->add_option("meshes", a->meshes, "input meshes (default: the 9 dev meshes)");
  cmd->add_option("--samples", a->samples, "metric samples per surface")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_flag("--json", a->json, "print the rows as JSON");
  add_fidelity_options(cmd, &a->fidelity);
  cmd->callback([a] { exit_code() = run_bench_level0(*a); });
}

}  // namespace

SEMIWAVE_REGISTER_COMMAND("bench-level0", setup_bench_level0);

}  // namespace semiwave::cli
