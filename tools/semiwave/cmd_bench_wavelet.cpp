// semiwave bench-wavelet [MESH...] [--levels J] [--steps a,b,c] [--tangent-ratio r,...]
//                        [--deadzone t,...] [--base-faces N] [--no-update]
//                        [--transforms name,...] [--json]
// Per transform (linear, Loop, butterfly, butterfly-normal, loop-crease,
// butterfly-normal-crease; without and with the 1/8 edge update, and Loop / Loop-crease with
// Loop's vertex rule):
// open-loop coefficient energy per level and its normal share; with an update, how far the
// open-loop coarse levels (the base: column "base off") move off the remesh's vertices (max,
// / diag); closed-loop coding at three steps (fractions of the bbox diagonal): zeroth-order
// entropy of the quantized symbols (bits per finest vertex), vertex RMS and max error and
// surface distance to the unquantized remesh, the decoded coarse levels' offset from it (with
// an update also coded from the remesh's own base vertices, rows "(prefix base)": what the
// stream encoder gives the base coder today, the others use the open-loop base); analysis
// and synthesis throughput (finest-level vertices per second, whole pyramid, stencils
// prebuilt); for the crease transforms the share of each level's new vertices on crease edges.
// Without MESH: procedural surfaces (sphere, torus, height field with boundary). With MESH: base
// domain + remesh (parametric sampling) at J, as the encoder does.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "codec/common/quantization.h"
#include "codec/common/semi_regular.h"
#include "codec/common/wavelet.h"
#include "codec/encoder/base_domain/base_domain.h"
#include "codec/encoder/base_domain/surface_locator.h"
#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/mesh/mesh_repair.h"
#include "codec/encoder/mesh/procedural_meshes.h"
#include "codec/encoder/metric/surface_distance.h"
#include "codec/encoder/remesh/remesh.h"
#include "codec/encoder/wavelet/analysis.h"
#include "codec/encoder/wavelet/closed_loop.h"
#include "codec/encoder/wavelet/quantize.h"
#include "tools/semiwave/command.h"

namespace semiwave::cli {
namespace {

struct BenchArgs {
  std::vector<std::string> meshes;
  int levels = 5;
  std::vector<double> steps = {1.0 / 256, 1.0 / 1024, 1.0 / 4096};
  std::vector<double> tangent_ratios = {1.0};
  std::vector<double> deadzones = {0.0};
  int base_faces = 0;
  size_t samples = 50000;
  bool json = false;
  bool no_update = false;
  std::vector<std::string> transforms;  // empty: all
};

struct Subject {
  std::string name;
  std::vector<Triangle> base_triangles;
  uint32_t base_vertices = 0;
  std::vector<Vec3> finest;  // filled once the hierarchy exists
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// --- procedural subjects -------------------------------------------------------------------

Vec3 flat_point(const TriMesh& base, const DomainPoint& p) {
  const Triangle& t = base.triangles[p.face];
  return (1.0 - p.u - p.v) * base.positions[t[0]] + p.u * base.positions[t[1]] +
         p.v * base.positions[t[2]];
}

std::vector<Vec3> procedural_positions(int kind, const TriMesh& base,
                                       const SemiRegularHierarchy& h) {
  std::vector<Vec3> out;
  out.reserve(h.domain_points().size());
  for (const DomainPoint& d : h.domain_points()) {
    const Vec3 p = flat_point(base, d);
    if (kind == 0) {
      out.push_back(normalized(p));
    } else if (kind == 1) {
      const Vec3 ring = normalized(Vec3{p.x, p.y, 0.0});
      out.push_back(ring + 0.35 * normalized(p - ring));
    } else {
      out.push_back({p.x, p.y, 0.15 * std::sin(3 * p.x) * std::cos(2 * p.y)});
    }
  }
  return out;
}

// --- measurements --------------------------------------------------------------------------

double entropy_bits(const std::vector<int32_t>& symbols) {
  std::unordered_map<int32_t, size_t> counts;
  for (int32_t s : symbols) ++counts[s];
  double bits = 0;
  const double n = static_cast<double>(symbols.size());
  for (const auto& [s, c] : counts) bits -= static_cast<double>(c) * std::log2(c / n);
  return bits;
}

TriMesh level_mesh(const SemiRegularHierarchy& h, int level, const std::vector<Vec3>& p) {
  TriMesh m;
  m.positions.assign(p.begin(), p.begin() + h.vertex_count(level));
  m.triangles = h.triangles(level);
  return m;
}

// Closed-loop coding from `base`: entropy of the symbols, vertex and surface error of the
// finest level ({"error": ...} if the closed loop refuses).
nlohmann::json code_closed_loop(const SemiRegularHierarchy& h, const std::vector<Vec3>& finest,
                                const std::vector<Vec3>& base, const SurfaceDistanceReference* ref,
                                WaveletTransform transform, WaveletUpdate update,
                                const std::vector<ComponentSteps>& steps, double deadzone) {
  const int levels = h.levels();
  const double diag = bounding_box(finest).diagonal();
  const double vertices = static_cast<double>(finest.size());
  auto r = wavelet::encode_closed_loop(h, base, finest, transform, update, steps, deadzone);
  if (!r.is_ok()) return {{"error", r.status().to_string()}};
  double bits = 0, normal_bits = 0;
  size_t zeros = 0, symbols = 0;
  for (int j = 1; j <= levels; ++j) {
    const QuantizedLevel& l = r.value().levels[j];
    const double bn = entropy_bits(l.normal);
    normal_bits += bn;
    bits += bn + entropy_bits(l.tangent) + entropy_bits(l.bitangent);
    for (const auto* comp : {&l.normal, &l.tangent, &l.bitangent}) {
      zeros += static_cast<size_t>(std::count(comp->begin(), comp->end(), 0));
      symbols += comp->size();
    }
  }
  const std::vector<Vec3>& rec = r.value().reconstruction[levels];
  double se = 0, worst = 0;
  for (size_t i = 0; i < finest.size(); ++i) {
    se += squared_norm(rec[i] - finest[i]);
    worst = std::max(worst, distance(rec[i], finest[i]));
  }
  const double vertex_rms = std::sqrt(se / vertices) / diag;
  nlohmann::json entry = {{"bits_per_vertex", bits / vertices},
                          {"normal_bits_share", bits > 0 ? normal_bits / bits : 0.0},
                          {"zero_fraction", static_cast<double>(zeros) / symbols},
                          {"vertex_rms", vertex_rms},
                          {"vertex_max", worst / diag},
                          {"vertex_psnr", 20 * std::log10(1.0 / vertex_rms)}};
  if (ref) {
    const SurfaceDistance d = ref->measure(level_mesh(h, levels, rec));
    entry["surface_rms"] = d.rms;
    entry["surface_psnr"] = d.psnr;
  }
  // What a viewer shows at the coarser levels: the decoded level j against the remesh's
  // vertices (max, / diag; j = 0..J-1).
  nlohmann::json previews = nlohmann::json::array();
  for (int j = 0; j < levels; ++j) {
    double offset = 0;
    for (uint32_t v = 0; v < h.vertex_count(j); ++v)
      offset = std::max(offset, distance(r.value().reconstruction[j][v], finest[v]));
    previews.push_back(offset / diag);
  }
  entry["level_offset_max"] = previews;
  return entry;
}

nlohmann::json bench_transform(const BenchArgs& args, const SemiRegularHierarchy& h,
                               const std::vector<Vec3>& finest, const SurfaceDistanceReference* ref,
                               WaveletTransform transform, WaveletUpdate update) {
  const int levels = h.levels();
  const double diag = bounding_box(finest).diagonal();
  nlohmann::json out = {{"transform", wavelet_transform_name(transform)},
                        {"update", wavelet_update_name(update)}};

  // Throughput with stencils prebuilt (the decoder builds each once per level).
  auto t0 = std::chrono::steady_clock::now();
  std::vector<LevelStencil> stencils(levels + 1);
  for (int j = 1; j <= levels; ++j)
    stencils[j] = build_level_stencil(transform, h, j, update).value();
  const double stencil_seconds = seconds_since(t0);
  std::vector<std::vector<Vec3>> coarse(levels + 1), details(levels + 1);
  double analysis_seconds = 1e30, synthesis_seconds = 1e30;
  std::vector<Vec3> current, next;
  for (int rep = 0; rep < 5; ++rep) {  // best of 5: the machine is shared
    t0 = std::chrono::steady_clock::now();
    coarse[levels] = finest;
    for (int j = levels; j >= 1; --j) {
      (void)wavelet::analyze_level(stencils[j], update, coarse[j], &coarse[j - 1], &details[j]);
    }
    analysis_seconds = std::min(analysis_seconds, seconds_since(t0));
    t0 = std::chrono::steady_clock::now();
    current = coarse[0];
    for (int j = 1; j <= levels; ++j) {
      (void)synthesize_level(stencils[j], update, current, details[j], &next);
      current.swap(next);
    }
    synthesis_seconds = std::min(synthesis_seconds, seconds_since(t0));
  }
  double pr_error = 0;
  for (size_t i = 0; i < finest.size(); ++i)
    pr_error = std::max(pr_error, distance(current[i], finest[i]));
  const double vertices = static_cast<double>(finest.size());
  out["stencil_seconds"] = stencil_seconds;
  out["analysis_vertices_per_second"] = vertices / analysis_seconds;
  out["synthesis_vertices_per_second"] = vertices / synthesis_seconds;
  out["perfect_reconstruction_error"] = pr_error / diag;

  // Open-loop energy per level (relative to diag^2) and normal share.
  nlohmann::json energy = nlohmann::json::array();
  double total_n = 0, total = 0;
  for (int j = 1; j <= levels; ++j) {
    double en = 0, et = 0;
    for (const Vec3& d : details[j]) {
      en += d.x * d.x;
      et += d.y * d.y + d.z * d.z;
    }
    total_n += en;
    total += en + et;
    energy.push_back({{"level", j},
                      {"energy", (en + et) / (diag * diag)},
                      {"normal_share", en + et > 0 ? en / (en + et) : 0.0}});
  }
  out["energy"] = energy;
  out["normal_share"] = total > 0 ? total_n / total : 0.0;
  if (has_crease_rules(transform)) {
    // Share of each level's new vertices on crease edges, tagged on the open-loop coarse level
    // (the decoder's tags differ by quantization only).
    nlohmann::json share = nlohmann::json::array();
    std::vector<LocalFrame> frames;
    std::vector<uint8_t> crease;
    for (int j = 1; j <= levels; ++j) {
      compute_frames(stencils[j], coarse[j - 1], &frames, &crease);
      const auto tagged = std::count(crease.begin(), crease.end(), uint8_t{1});
      share.push_back(crease.empty() ? 0.0 : static_cast<double>(tagged) / crease.size());
    }
    out["crease_share"] = share;
  }
  // The open-loop base (what the base coder gets with an update) against the remesh's base
  // vertices: approximating updates move it off the surface (inverse Loop amplifies).
  nlohmann::json offsets = nlohmann::json::array();  // [j] for the coarse levels j = 0..J-1
  for (int j = 0; j < levels; ++j) {
    double offset = 0;
    for (uint32_t v = 0; v < h.vertex_count(j); ++v)
      offset = std::max(offset, distance(coarse[j][v], finest[v]));
    offsets.push_back(offset / diag);
  }
  out["coarse_offset_max"] = offsets;
  out["base_offset_max"] = offsets[0];

  // Closed-loop coding at each step.
  const std::vector<Vec3> prefix(finest.begin(), finest.begin() + h.vertex_count(0));
  const std::vector<Vec3>& base = update == WaveletUpdate::kNone ? prefix : coarse[0];
  nlohmann::json coded = nlohmann::json::array();
  for (double ratio : args.tangent_ratios)
    for (double deadzone : args.deadzones)
      for (double step : args.steps) {
        wavelet::QuantizationOptions q;
        q.step = step;
        q.tangent_ratio = ratio;
        q.deadzone = deadzone;
        const auto steps = wavelet::derive_steps(q, diag, levels);
        nlohmann::json entry =
            code_closed_loop(h, finest, base, ref, transform, update, steps, deadzone);
        if (entry.contains("error")) {
          coded.push_back({{"step", step}, {"error", entry["error"]}});
          continue;
        }
        entry["step"] = step;
        entry["tangent_ratio"] = ratio;
        entry["deadzone"] = deadzone;
        if (ref) entry["kappa"] = entry["surface_rms"].get<double>() / (step / std::sqrt(12.0));
        // With an update: the same coding from the remesh's own base vertices, which is what
        // the stream encoder gives the base coder today (codec/encoder/stream/encode_mesh.cpp).
        if (update != WaveletUpdate::kNone)
          entry["prefix_base"] =
              code_closed_loop(h, finest, prefix, ref, transform, update, steps, deadzone);
        coded.push_back(entry);
      }
  out["closed_loop"] = coded;
  return out;
}

void print_table(const nlohmann::json& subject) {
  std::printf(
      "\n== %s: %s vertices, %s base faces, J = %d\n", subject["name"].get<std::string>().c_str(),
      std::to_string(subject["vertices"].get<size_t>()).c_str(),
      std::to_string(subject["base_faces"].get<size_t>()).c_str(), subject["levels"].get<int>());
  std::printf("%-23s %-11s %7s  %-40s %9s %9s %9s\n", "transform", "update", "n-share",
              "energy per level (1..J, / diag^2)", "anal Mv/s", "synt Mv/s", "base off");
  for (const auto& t : subject["transforms"]) {
    std::string e;
    char buf[32];
    for (const auto& l : t["energy"]) {
      std::snprintf(buf, sizeof buf, "%.1e ", l["energy"].get<double>());
      e += buf;
    }
    std::printf(
        "%-23s %-11s %7.3f  %-40s %9.2f %9.2f %9.2e\n", t["transform"].get<std::string>().c_str(),
        t["update"].get<std::string>().c_str(), t["normal_share"].get<double>(), e.c_str(),
        t["analysis_vertices_per_second"].get<double>() / 1e6,
        t["synthesis_vertices_per_second"].get<double>() / 1e6, t["base_offset_max"].get<double>());
    if (t.contains("crease_share")) {
      std::string c;
      for (const auto& f : t["crease_share"]) {
        std::snprintf(buf, sizeof buf, "%.4f ", f.get<double>());
        c += buf;
      }
      std::printf("%-23s %-11s crease share per level (1..J): %s\n", "", "", c.c_str());
    }
  }
  std::printf("%-23s %-11s %9s %5s %5s %9s %8s %10s %9s %11s\n", "transform", "update", "step",
              "t/n", "dz", "bits/vtx", "zeros", "vtx PSNR", "vtx max", "surf PSNR");
  for (const auto& t : subject["transforms"]) {
    for (const auto& c : t["closed_loop"]) {
      if (c.contains("error")) continue;
      std::printf("%-23s %-11s %9.2e %5.2f %5.2f %9.3f %8.3f %10.2f %9.2e %11s\n",
                  t["transform"].get<std::string>().c_str(), t["update"].get<std::string>().c_str(),
                  c["step"].get<double>(), c["tangent_ratio"].get<double>(),
                  c["deadzone"].get<double>(), c["bits_per_vertex"].get<double>(),
                  c["zero_fraction"].get<double>(), c["vertex_psnr"].get<double>(),
                  c["vertex_max"].get<double>(),
                  c.contains("surface_psnr")
                      ? std::to_string(c["surface_psnr"].get<double>()).substr(0, 6).c_str()
                      : "-");
      if (c.contains("prefix_base") && !c["prefix_base"].contains("error")) {
        const auto& p = c["prefix_base"];
        std::printf("%-23s %-11s %9s %5s %5s %9.3f %8.3f %10.2f %9.2e %11s\n", "  (prefix base)",
                    "", "", "", "", p["bits_per_vertex"].get<double>(),
                    p["zero_fraction"].get<double>(), p["vertex_psnr"].get<double>(),
                    p["vertex_max"].get<double>(),
                    p.contains("surface_psnr")
                        ? std::to_string(p["surface_psnr"].get<double>()).substr(0, 6).c_str()
                        : "-");
      }
    }
  }
}

int run_bench(const BenchArgs& args) {
  if (args.levels < 1 || args.levels > 8) {
    return report_error(Status(StatusCode::kInvalidArgument, "--levels must be in 1..8"));
  }
  for (const std::string& name : args.transforms) {
    if (name != "linear" && name != "loop" && name != "butterfly" && name != "butterfly-normal" &&
        name != "loop-crease" && name != "butterfly-normal-crease") {
      return report_error(
          Status(StatusCode::kInvalidArgument, "--transforms: unknown transform '" + name + "'"));
    }
  }
  nlohmann::json subjects = nlohmann::json::array();
  auto bench_subject = [&](const std::string& name, const SemiRegularHierarchy& h,
                           const std::vector<Vec3>& finest, const SurfaceDistanceReference* ref) {
    nlohmann::json s = {{"name", name},
                        {"levels", h.levels()},
                        {"vertices", finest.size()},
                        {"base_faces", h.base_face_count()}};
    nlohmann::json transforms = nlohmann::json::array();
    for (WaveletTransform t :
         {WaveletTransform::kLinear, WaveletTransform::kLoop, WaveletTransform::kButterfly,
          WaveletTransform::kButterflyNormal, WaveletTransform::kLoopCrease,
          WaveletTransform::kButterflyNormalCrease}) {
      if (!args.transforms.empty() &&
          std::find(args.transforms.begin(), args.transforms.end(), wavelet_transform_name(t)) ==
              args.transforms.end()) {
        continue;
      }
      for (WaveletUpdate u :
           {WaveletUpdate::kNone, WaveletUpdate::kEdgeEighth, WaveletUpdate::kLoopVertex}) {
        if (args.no_update && u != WaveletUpdate::kNone) continue;
        if (!is_valid_wavelet_pair(t, u)) continue;
        transforms.push_back(bench_transform(args, h, finest, ref, t, u));
      }
    }
    s["transforms"] = transforms;
    if (!args.json) print_table(s);
    subjects.push_back(s);
  };

  if (args.meshes.empty()) {
    const TriMesh bases[3] = {icosphere(0), torus(8, 5), planar_grid(4, 4)};
    const char* names[3] = {"sphere (icosahedron base)", "torus", "height field (boundary)"};
    for (int kind = 0; kind < 3; ++kind) {
      auto h = SemiRegularHierarchy::build(static_cast<uint32_t>(bases[kind].positions.size()),
                                           bases[kind].triangles, args.levels);
      if (!h.is_ok()) return report_error(h.status());
      const std::vector<Vec3> finest = procedural_positions(kind, bases[kind], h.value());
      DistanceOptions distance_options;
      distance_options.samples = args.samples;
      const SurfaceDistanceReference ref(level_mesh(h.value(), args.levels, finest),
                                         distance_options);
      bench_subject(names[kind], h.value(), finest, &ref);
    }
  }
  for (const std::string& path : args.meshes) {
    Result<TriMesh> input = read_mesh_for_codec(path);
    if (!input.is_ok()) return report_error(input.status());
    BaseDomainOptions options;
    options.target_base_faces = args.base_faces;
    Result<BaseDomain> domain = build_base_domain(input.value(), options);
    if (!domain.is_ok()) return report_error(domain.status());
    const BaseDomain& d = domain.value();
    const SurfaceLocator locator(d);
    auto h = SemiRegularHierarchy::build(static_cast<uint32_t>(d.base.positions.size()),
                                         d.base.triangles, args.levels);
    if (!h.is_ok()) return report_error(h.status());
    Result<Remesh> r =
        remesh(d, locator, h.value(), identity_face_map(d.base.triangles.size()), RemeshOptions{});
    if (!r.is_ok()) return report_error(r.status());
    // Quantization error is measured against the unquantized remesh (the transform's input).
    DistanceOptions distance_options;
    distance_options.samples = args.samples;
    const SurfaceDistanceReference ref(level_mesh(h.value(), args.levels, r.value().positions),
                                       distance_options);
    bench_subject(path, h.value(), r.value().positions, &ref);
  }
  if (args.json) std::cout << nlohmann::json{{"subjects", subjects}}.dump(2) << "\n";
  return 0;
}

}  // namespace

void setup_bench_wavelet(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* sub = app.add_subcommand(
      "bench-wavelet",
      "Wavelet transforms: coefficient energy, normal share, entropy at three steps, throughput");
  sub->add_option("meshes", args->meshes, "Input meshes (none: procedural surfaces)");
  sub->add_option("--levels,-J", args->levels, "Subdivision levels (default 5)");
  sub->add_option("--steps", args->steps, "Three quantization steps (fractions of the diagonal)")
      ->delimiter(',');
  sub->add_option("--tangent-ratio", args->tangent_ratios,
                  "Tangential / normal step ratios to try (default 1)")
      ->delimiter(',');
  sub->add_option("--deadzone", args->deadzones, "Deadzones theta in [0, 0.5) to try (default 0)")
      ->delimiter(',');
  sub->add_option("--base-faces", args->base_faces, "Target base faces (0: automatic)");
  sub->add_option("--samples", args->samples, "Surface-distance samples (default 50000)");
  sub->add_flag("--json", args->json, "JSON output");
  sub->add_flag("--no-update", args->no_update, "Skip the transforms with an update step");
  sub->add_option("--transforms", args->transforms,
                  "Only these transforms (linear, loop, butterfly, butterfly-normal, loop-crease, "
                  "butterfly-normal-crease)")
      ->delimiter(',');
  sub->callback([args] { exit_code() = run_bench(*args); });
}

SEMIWAVE_REGISTER_COMMAND("bench-wavelet", setup_bench_wavelet);

}  // namespace semiwave::cli
