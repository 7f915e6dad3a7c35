// `semiwave bench-regions MESH... [--regions 4,8,16,32] [--area 0.1] [--step S] [--base-faces N]
// [--json]`:
// issue #16's region goal, measured. Each mesh is prepared once (base domain, remesh) and
// written as a format 2.0 region stream for each region count R. A region of about `area` of
// the surface is taken: the groups whose box centres are nearest the input's first vertex,
// until their finest-level area reaches the fraction. A viewer fetching it by byte range
// (region_fetch.h: preamble, HEAD, BASE, region index, the region's chunks, DONE) is compared
// with the whole stream on the input vertices whose nearest point on the fully decoded mesh
// lies in the region: RMS distance to each decoded mesh, as PSNR against the input's bbox
// diagonal; fetched alone, with its halo (every group sharing a base vertex with it), and
// with the halo's levels but the finest one (what `decode --halo` fetches) or two. The goal:
// the region's full local quality (within 0.1 dB) from at most 20 % of the stream's bytes
// beyond the fixed part (preamble, header, base, index, end chunk); its verdict in --json is
// the one of the halo without its finest level.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numeric>
#include <string>
#include <vector>

#include "codec/decoder/semiwave_decoder.hpp"
#include "codec/encoder/mesh/mesh_repair.h"
#include "codec/encoder/metric/surface_distance.h"
#include "codec/encoder/stream/encode_mesh.h"
#include "codec/encoder/wavelet/quantize.h"
#include "format/container.h"
#include "tools/semiwave/command.h"
#include "tools/semiwave/region_fetch.h"

namespace semiwave::cli {
namespace {

struct BenchRegionsArgs {
  std::vector<std::string> meshes;
  std::vector<unsigned> regions = {4, 8, 16, 32, 64};
  double area = 0.1;
  double step = 0;     // 0: the encoder's default
  int base_faces = 0;  // 0: the encoder's automatic base size
  bool json = false;
};

struct Decoded {
  TriMesh mesh;
  int level = 0;
};

Result<Decoded> finest_mesh(const Decoder& d) {
  Decoded out;
  out.level = d.level_count() - 1;
  std::vector<double> xyz;
  std::vector<uint32_t> idx;
  if (d.predicted_mesh(out.level, &xyz, &idx) != SWV_OK) {
    return Status(StatusCode::kInternal, "decoder gave no finest level");
  }
  for (size_t v = 0; v < xyz.size(); v += 3) {
    out.mesh.positions.push_back({xyz[v], xyz[v + 1], xyz[v + 2]});
  }
  for (size_t t = 0; t < idx.size(); t += 3) {
    out.mesh.triangles.push_back({idx[t], idx[t + 1], idx[t + 2]});
  }
  return out;
}

double rms(const std::vector<double>& d, const std::vector<size_t>& which) {
  double s = 0;
  for (size_t i : which) s += d[i] * d[i];
  return std::sqrt(s / std::max<size_t>(1, which.size()));
}

double psnr(double rms_error, double diagonal) { return 20 * std::log10(diagonal / rms_error); }

struct RegionRow {
  unsigned regions = 0;
  size_t stream_bytes = 0, fixed_bytes = 0, region_bytes = 0;
  size_t groups_taken = 0, region_vertices = 0;
  size_t halo_groups = 0, halo_bytes = 0;
  double area_fraction = 0, full_psnr = 0, region_psnr = 0, base_psnr = 0, halo_psnr = 0;
  // The halo without its finest level, and without its two finest (`decode --halo` fetches
  // the first: region_fetch.h).
  size_t coarser_halo_bytes[2] = {0, 0};
  double coarser_halo_psnr[2] = {0, 0};
};

Result<RegionRow> measure(const stream::StreamInput& prepared, unsigned regions, double area,
                          const TriMesh& input, double diagonal) {
  stream::StreamInput in = prepared;
  in.options.writer.layered.regions = regions;
  in.options.writer.layered.region_index = true;
  Result<stream::EncodedStream> e = stream::encode_stream(in);
  if (!e.is_ok()) return e.status();
  const std::vector<uint8_t>& bytes = e.value().bytes;
  RegionRow row;
  row.regions = regions;
  row.stream_bytes = bytes.size();
  Decoder full;
  if (full.feed(bytes) != SWV_OK || full.finish() != SWV_OK) {
    return Status(StatusCode::kInternal, "full stream refused: " + full.error_message());
  }
  Result<Decoded> whole = finest_mesh(full);
  if (!whole.is_ok()) return whole.status();
  const TriMesh& fm = whole.value().mesh;
  const size_t per_face = size_t{1} << (2 * whole.value().level);

  // The index alone (no region fetched): groups, boxes, and the stream's fixed part.
  Decoder probe;
  RegionFetch none;
  Status s = fetch_regions(
      bytes, [](const swv_region_info&) { return false; }, &probe, &none);
  if (!s.is_ok()) return s;
  row.fixed_bytes = none.bytes_fetched;
  std::vector<swv_region_info> infos(none.region_count);
  for (uint32_t r = 0; r < none.region_count; ++r) probe.region(r, &infos[r]);
  std::vector<double> group_area(infos.size(), 0);
  double total_area = 0;
  for (size_t r = 0; r < infos.size(); ++r) {
    for (size_t t = infos[r].first_face * per_face;
         t < (infos[r].first_face + infos[r].face_count) * per_face; ++t) {
      group_area[r] += triangle_area(fm, fm.triangles[t]);
    }
    total_area += group_area[r];
  }
  // Groups by the distance of their box centre to the seed, until the area fraction.
  const Vec3 seed = input.positions[0];
  std::vector<size_t> order(infos.size());
  std::iota(order.begin(), order.end(), 0);
  auto centre_distance = [&](size_t r) {
    const Vec3 c = {0.5 * (infos[r].bbox_min[0] + infos[r].bbox_max[0]),
                    0.5 * (infos[r].bbox_min[1] + infos[r].bbox_max[1]),
                    0.5 * (infos[r].bbox_min[2] + infos[r].bbox_max[2])};
    return norm(c - seed);
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return centre_distance(a) < centre_distance(b); });
  std::vector<bool> taken(infos.size(), false);
  double taken_area = 0;
  for (size_t r : order) {
    if (taken_area >= area * total_area) break;
    taken[r] = true;
    taken_area += group_area[r];
    ++row.groups_taken;
  }
  row.area_fraction = taken_area / total_area;

  // The region's groups grown by every group with a base vertex on them (the halo whose
  // coefficients the region's stencils and shared boundary vertices read).
  std::vector<double> xyz;
  std::vector<uint32_t> base_tris;
  if (full.mesh(0, &xyz, &base_tris) != SWV_OK) return Status(StatusCode::kInternal, "no base");
  std::vector<bool> near(xyz.size() / 3, false);
  auto group_vertices = [&](size_t r, const std::function<void(uint32_t)>& f) {
    for (size_t i = 3 * size_t{infos[r].first_face};
         i < 3 * size_t{infos[r].first_face + infos[r].face_count}; ++i) {
      f(base_tris[i]);
    }
  };
  for (size_t r = 0; r < infos.size(); ++r) {
    if (taken[r]) group_vertices(r, [&](uint32_t v) { near[v] = true; });
  }
  std::vector<bool> halo = taken;
  for (size_t r = 0; r < infos.size(); ++r) {
    group_vertices(r, [&](uint32_t v) { halo[r] = halo[r] || near[v]; });
  }

  // Input vertices inside the region: nearest on the full mesh is on a region triangle.
  TriMesh region_part;
  region_part.positions = fm.positions;
  for (size_t r = 0; r < infos.size(); ++r) {
    if (!taken[r]) continue;
    for (size_t t = infos[r].first_face * per_face;
         t < (infos[r].first_face + infos[r].face_count) * per_face; ++t) {
      region_part.triangles.push_back(fm.triangles[t]);
    }
  }
  const std::vector<double> to_full = point_distances(fm, input.positions);
  const std::vector<double> to_part = point_distances(region_part, input.positions);
  std::vector<size_t> inside;
  for (size_t v = 0; v < input.positions.size(); ++v) {
    if (to_part[v] <= to_full[v] * (1 + 1e-9) + 1e-15 * diagonal) inside.push_back(v);
  }
  row.region_vertices = inside.size();
  row.full_psnr = psnr(rms(to_full, inside), diagonal);
  Result<Decoded> base = finest_mesh(probe);
  if (!base.is_ok()) return base.status();
  row.base_psnr = psnr(rms(point_distances(base.value().mesh, input.positions), inside), diagonal);

  // Fetches the groups in `wanted`; their bytes and the local PSNR they give.
  // With halo_levels_left_out >= 0, the halo too (region_fetch.h), without its chunks of the
  // finest halo_levels_left_out levels.
  auto fetch_groups = [&](const std::vector<bool>& wanted, size_t* bytes_out, double* psnr_out,
                          int halo_levels_left_out = -1) -> Status {
    Decoder d;
    RegionFetch fetched;
    Status f = fetch_regions(
        bytes,
        [&](const swv_region_info& info) {
          for (size_t r = 0; r < infos.size(); ++r) {
            if (infos[r].first_face == info.first_face) return static_cast<bool>(wanted[r]);
          }
          return false;
        },
        &d, &fetched, halo_levels_left_out >= 0, std::max(0, halo_levels_left_out));
    if (!f.is_ok()) return f;
    Result<Decoded> m = finest_mesh(d);
    if (!m.is_ok()) return m.status();
    *bytes_out = fetched.bytes_fetched;
    *psnr_out = psnr(rms(point_distances(m.value().mesh, input.positions), inside), diagonal);
    return Status::ok();
  };
  s = fetch_groups(taken, &row.region_bytes, &row.region_psnr);
  if (!s.is_ok()) return s;
  for (bool h : halo) row.halo_groups += h ? 1 : 0;
  s = fetch_groups(halo, &row.halo_bytes, &row.halo_psnr);
  if (!s.is_ok()) return s;
  for (int left_out = 1; left_out <= 2; ++left_out) {
    s = fetch_groups(taken, &row.coarser_halo_bytes[left_out - 1],
                     &row.coarser_halo_psnr[left_out - 1], left_out);
    if (!s.is_ok()) return s;
  }
  return row;
}

int run_bench_regions(const BenchRegionsArgs& a) {
  nlohmann::json out = nlohmann::json::array();
  if (!a.json) {
    std::printf(
        "%-20s %3s %7s %7s %6s %7s %6s %6s %6s | %6s %6s %-7s | %3s %6s %6s %-7s | %6s %6s %-7s | "
        "%6s %6s %s\n",
        "mesh", "R", "stream", "unsplit", "fixed", "groups", "area", "baseDB", "fullDB", "share",
        "dB", "goal", "halo", "share", "dB", "goal", "J-1", "dB", "goal", "J-2", "dB", "goal");
  }
  for (const std::string& path : a.meshes) {
    Result<TriMesh> input = read_mesh_for_codec(path);
    if (!input.is_ok()) return report_error(input.status());
    stream::EncodeMeshOptions o;
    o.base_faces = a.base_faces;
    o.stream.writer.format_major = format::kLayeredMajorVersion;
    // Region streams keep their base whole (no base units, FORMAT-2.md 3.3), and so does the
    // unsplit stream they are compared with.
    o.stream.writer.layered.region_index = true;
    o.stream.quantization =
        wavelet::recommended_quantization(a.step > 0 ? a.step : o.stream.quantization.step);
    Result<stream::PreparedMesh> prepared = stream::prepare_mesh(input.value(), o);
    if (!prepared.is_ok()) return report_error(prepared.status());
    const double diagonal = prepared.value().stream_input.bbox.diagonal();
    const std::string name = path.substr(path.find_last_of('/') + 1);
    // The same stream without groups, for the size the split costs.
    Result<stream::EncodedStream> plain = stream::encode_stream(prepared.value().stream_input);
    if (!plain.is_ok()) return report_error(plain.status());
    const size_t unsplit = plain.value().bytes.size();
    for (unsigned r : a.regions) {
      Result<RegionRow> row =
          measure(prepared.value().stream_input, r, a.area, input.value(), diagonal);
      if (!row.is_ok()) return report_error(row.status());
      const RegionRow& w = row.value();
      // Bytes beyond the fixed part (header, base, index, DONE) over the stream's bytes.
      auto share = [&](size_t fetched) {
        return static_cast<double>(fetched - w.fixed_bytes) / static_cast<double>(w.stream_bytes);
      };
      auto verdict = [&](size_t fetched, double local) {
        const bool reached = local >= w.full_psnr - 0.1;
        return reached && share(fetched) <= 0.2 ? "met" : reached ? "bytes" : "quality";
      };
      if (a.json) {
        out.push_back({{"mesh", name},
                       {"regions", w.regions},
                       {"stream_bytes", w.stream_bytes},
                       {"unsplit_stream_bytes", unsplit},
                       {"fixed_bytes", w.fixed_bytes},
                       {"groups_taken", w.groups_taken},
                       {"area_fraction", w.area_fraction},
                       {"region_input_vertices", w.region_vertices},
                       {"base_psnr", w.base_psnr},
                       {"full_psnr", w.full_psnr},
                       {"region_bytes", w.region_bytes},
                       {"region_share", share(w.region_bytes)},
                       {"region_psnr", w.region_psnr},
                       {"halo_groups", w.halo_groups},
                       {"halo_bytes", w.halo_bytes},
                       {"halo_share", share(w.halo_bytes)},
                       {"halo_psnr", w.halo_psnr},
                       {"halo_goal", verdict(w.halo_bytes, w.halo_psnr)},
                       {"coarser_halo_bytes", w.coarser_halo_bytes[0]},
                       {"coarser_halo_share", share(w.coarser_halo_bytes[0])},
                       {"coarser_halo_psnr", w.coarser_halo_psnr[0]},
                       {"coarser2_halo_bytes", w.coarser_halo_bytes[1]},
                       {"coarser2_halo_share", share(w.coarser_halo_bytes[1])},
                       {"coarser2_halo_psnr", w.coarser_halo_psnr[1]},
                       {"goal", verdict(w.coarser_halo_bytes[0], w.coarser_halo_psnr[0])}});
      } else {
        std::printf(
            "%-20s %3u %7zu %7zu %6zu %3zu/%-3zu %5.1f%% %6.2f %6.2f | %5.1f%% %6.2f %-7s | %3zu "
            "%5.1f%% %6.2f %-7s | %5.1f%% %6.2f %-7s | %5.1f%% %6.2f %s\n",
            name.c_str(), w.regions, w.stream_bytes, unsplit, w.fixed_bytes, w.groups_taken,
            static_cast<size_t>(w.regions), 100 * w.area_fraction, w.base_psnr, w.full_psnr,
            100 * share(w.region_bytes), w.region_psnr, verdict(w.region_bytes, w.region_psnr),
            w.halo_groups, 100 * share(w.halo_bytes), w.halo_psnr,
            verdict(w.halo_bytes, w.halo_psnr), 100 * share(w.coarser_halo_bytes[0]),
            w.coarser_halo_psnr[0], verdict(w.coarser_halo_bytes[0], w.coarser_halo_psnr[0]),
            100 * share(w.coarser_halo_bytes[1]), w.coarser_halo_psnr[1],
            verdict(w.coarser_halo_bytes[1], w.coarser_halo_psnr[1]));
        std::fflush(stdout);
      }
    }
  }
  if (a.json) std::cout << out.dump(2) << "\n";
  return 0;
}

void setup_bench_regions(CLI::App& app) {
  auto a = std::make_shared<BenchRegionsArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bench-regions",
      "Region streams (format 2 --regions R): bytes a viewer fetches for a region of about "
      "--area of the surface against the whole stream, and the local PSNR each gives");
  cmd->add_option("MESH", a->meshes, "input meshes")->required();
  cmd->add_option("--regions", a->regions, "region counts to measure")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--area", a->area, "fraction of the surface the region covers")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--step", a->step, "normal quantization step (relative to the diagonal)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--base-faces", a->base_faces,
                  "target base mesh faces, as encode's (0: automatic; the levels follow)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--json", a->json, "one JSON row per mesh and region count");
  cmd->callback([a] { exit_code() = run_bench_regions(*a); });
}

}  // namespace

SEMIWAVE_REGISTER_COMMAND("bench-regions", setup_bench_regions);

}  // namespace semiwave::cli
