// `semiwave decode IN.swv OUT_MESH [--level k] [--bytes N | --region BOX] [--adaptive]
// [--best-effort] [--json]`: decodes a stream (or its first N bytes, as a viewer mid-download
// does, or only the regions of a region stream that meet a box, as a viewer fetching by byte
// range does) and writes one level, or the adaptive mesh (each base face at its own level).
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "codec/decoder/semiwave_decoder.hpp"
#include "codec/encoder/mesh/mesh_io.h"
#include "tools/semiwave/command.h"
#include "tools/semiwave/region_fetch.h"

namespace semiwave::cli {
namespace {

struct DecodeArgs {
  std::string in, out;
  int level = -1;  // -1: the finest available
  long long bytes = -1;
  bool best_effort = false;
  bool predict = false;  // levels beyond the ready ones: predicted, missing coefficients = 0
  bool json = false;
  std::vector<double> region;    // x0 y0 z0 x1 y1 z1, or empty
  bool halo = false;             // --region: also the regions sharing a base vertex with them
  bool halo_all_levels = false;  // their finest level too (the full stream's quality exactly)
  bool adaptive = false;  // every base face at its own finest level (swv_decoder_adaptive_mesh)
};

int run_decode(const DecodeArgs& a) {
  std::ifstream in(a.in, std::ios::binary);
  if (!in) return report_error(Status(StatusCode::kIoError, "cannot open '" + a.in + "'"));
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
  const bool prefix = a.bytes >= 0 && static_cast<size_t>(a.bytes) < bytes.size();
  if (prefix) bytes.resize(static_cast<size_t>(a.bytes));

  Decoder d;
  swv_status s = SWV_OK;
  RegionFetch fetched;
  const bool by_region = !a.region.empty();
  if (by_region) {
    const double lo[3] = {a.region[0], a.region[1], a.region[2]};
    const double hi[3] = {a.region[3], a.region[4], a.region[5]};
    const Status f = fetch_regions(
        bytes, [&](const swv_region_info& r) { return region_box_meets(r, lo, hi); }, &d, &fetched,
        a.halo || a.halo_all_levels, a.halo_all_levels ? 0 : 1);
    if (!f.is_ok()) return report_error(Status(f.code(), a.in + ": " + f.message()));
  } else {
    s = d.feed(bytes);
    // A prefix is expected to stop mid-stream; a whole file must be complete.
    if (s == SWV_OK && !prefix) s = d.finish();
  }
  const int ready = d.levels_ready();
  const int total = d.level_count();
  std::string warning;
  if (s != SWV_OK) {
    const std::string what = a.in + ": " + d.error_message();
    if (!a.best_effort || ready == 0) {
      return report_error(Status(
          s == SWV_ERROR_NOT_A_STREAM || s == SWV_ERROR_UNSUPPORTED_VERSION
              ? StatusCode::kUnsupportedFormat
              : StatusCode::kMalformedInput,
          what + (ready ? " (--best-effort writes level " + std::to_string(ready - 1) + ")" : "")));
    }
    warning = what;
  }
  if (ready == 0) {
    return report_error(
        Status(StatusCode::kMalformedInput, a.in + ": no level complete within the first " +
                                                std::to_string(bytes.size()) +
                                                " bytes (the base mesh ends later)"));
  }
  const int available = a.predict ? total : ready;
  int level = a.level < 0 ? available - 1 : a.level;
  if (level >= available) {
    return report_error(
        Status(StatusCode::kInvalidArgument,
               "level " + std::to_string(level) + " is not available: " + std::to_string(ready) +
                   " of " + std::to_string(total) + " levels are complete" +
                   (prefix ? " within the first " + std::to_string(bytes.size()) + " bytes" : "")));
  }
  TriMesh mesh;
  std::vector<double> xyz;
  std::vector<uint32_t> idx;
  const bool predicted = !a.adaptive && level >= ready;
  const swv_status got = a.adaptive  ? d.adaptive_mesh(&xyz, &idx)
                         : predicted ? d.predicted_mesh(level, &xyz, &idx)
                                     : d.mesh(level, &xyz, &idx);
  if (got != SWV_OK) {
    return report_error(Status(StatusCode::kInternal, "decoder refused a ready level"));
  }
  mesh.positions.resize(xyz.size() / 3);
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    mesh.positions[v] = {xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2]};
  }
  mesh.triangles.resize(idx.size() / 3);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    mesh.triangles[f] = {idx[3 * f], idx[3 * f + 1], idx[3 * f + 2]};
  }
  const Status written = write_mesh(a.out, mesh);
  if (!written.is_ok()) return report_error(written);
  if (!warning.empty()) {
    std::cerr << "semiwave: warning: " << warning << "; best effort: wrote level " << level
              << ", the finest before the error\n";
  }
  if (a.json) {
    nlohmann::json j = {{"input", a.in},
                        {"output", a.out},
                        {"bytes_read", by_region ? fetched.bytes_fetched : bytes.size()},
                        {"level", level},
                        {"predicted", predicted},
                        {"adaptive", a.adaptive},
                        {"levels_ready", ready},
                        {"levels_in_stream", total},
                        {"complete", d.complete()},
                        {"vertices", mesh.positions.size()},
                        {"triangles", mesh.triangles.size()}};
    if (!warning.empty()) j["error"] = warning;
    if (by_region) {
      j["bytes_fetched"] = fetched.bytes_fetched;
      j["regions"] = fetched.region_count;
      j["regions_fetched"] = fetched.selected;
      j["halo_regions"] = fetched.halo_regions;
      j["ranges_fetched"] = fetched.ranges;
    }
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << (a.adaptive  ? "adaptive mesh up to level "
                  : predicted ? "predicted level "
                              : "decoded level ")
              << level << " of levels 0.." << total - 1
              << (predicted ? " from level " + std::to_string(ready - 1) : "") << " ("
              << mesh.positions.size() << " vertices, " << mesh.triangles.size()
              << " triangles) from ";
    if (by_region) {
      std::cout << fetched.bytes_fetched << " of " << bytes.size() << " bytes ("
                << fetched.selected.size() << " of " << fetched.region_count << " regions)";
    } else {
      std::cout << bytes.size() << " bytes" << (prefix ? " (prefix)" : "");
    }
    std::cout << " -> " << a.out << "\n";
  }
  return 0;
}

void setup_decode(CLI::App& app) {
  auto a = std::make_shared<DecodeArgs>();
  CLI::App* cmd = app.add_subcommand("decode",
                                     "Decode a Semiwave stream (.swv) and write one level as a "
                                     "mesh (.obj .off .ply .stl .glb .gltf)");
  cmd->add_option("IN", a->in, "the stream")->required();
  cmd->add_option("OUT_MESH", a->out, "the mesh to write (format by extension)")->required();
  cmd->add_option("--level", a->level, "level to write (default: the finest available)")
      ->check(CLI::NonNegativeNumber);
  auto* region = cmd->add_option(
      "--region", a->region,
      "x0,y0,z0,x1,y1,z1: a region stream (encode --format 2 --regions N) fetched as a viewer "
      "would, only the header, base mesh, region index and the chunks of the regions whose "
      "boxes meet this box; those regions are refined, the rest keep zero details");
  region->delimiter(',')->expected(6);
  cmd->add_option("--bytes", a->bytes,
                  "decode only the first N bytes, as a viewer mid-download; writes the finest "
                  "level complete within them")
      ->check(CLI::NonNegativeNumber)
      ->excludes(region);
  cmd->add_flag("--best-effort", a->best_effort,
                "on a corrupt or truncated stream, write the finest level before the error "
                "(warning on stderr, exit 0) instead of failing");
  cmd->add_flag("--predict", a->predict,
                "levels not yet complete are predicted from the finest complete one (missing "
                "coefficients taken as zero); the default level becomes the stream's finest");
  cmd->add_flag("--halo", a->halo,
                "with --region: also fetch the regions sharing a base vertex with those, all "
                "their levels but the finest, which the stencils inside the box read (within "
                "0.1 dB of the full stream there: README, Regions)")
      ->needs(region);
  cmd->add_flag("--halo-all-levels", a->halo_all_levels,
                "with --region: the halo with its finest level too (the full stream's "
                "positions inside the box exactly)")
      ->needs(region);
  cmd->add_flag("--adaptive", a->adaptive,
                "write the adaptive mesh: every base face at the finest level it has "
                "coefficients of (with --region: the fetched regions refined, the others base "
                "triangles), the coarse side of each edge between levels split to the finer "
                "side's vertices (no cracks, no T-junctions)");
  cmd->add_flag("--json", a->json, "print a JSON summary");
  cmd->callback([a] { exit_code() = run_decode(*a); });
}

}  // namespace

SEMIWAVE_REGISTER_COMMAND("decode", setup_decode);

}  // namespace semiwave::cli
