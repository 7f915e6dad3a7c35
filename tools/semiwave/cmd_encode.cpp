// `semiwave encode IN OUT.swv [--levels J] [--base-faces N] [--step S | --psnr P]
//  [--transform loop|butterfly|linear|butterfly-normal|loop-crease|butterfly-normal-crease]
//  [--update none|edge-eighth|loop-vertex]
//  [--param shape-preserving|harmonic|mean-value] [--coefficient-coding 0|1] [--threads N]
//  [--json]`:
// the whole encoder (codec/encoder/stream/encode_mesh.h). A progress line on a terminal,
// quiet otherwise; --json prints sizes and per-stage timings.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "codec/common/wavelet.h"
#include "codec/encoder/stream/encode_mesh.h"
#include "codec/encoder/wavelet/quantize.h"
#include "tools/semiwave/command.h"
#include "tools/semiwave/domain_report.h"
#include "tools/semiwave/encode_progress.h"
#include "tools/semiwave/fidelity_options.h"
#include "tools/semiwave/repair_json.h"

namespace semiwave::cli {
namespace {

using stream::EncodeMeshOptions;
using stream::MeshEncoding;
using stream::ProgressFunction;
using stream::StageSeconds;

struct EncodeArgs {
  std::string in, out;
  int levels = stream::kAutomaticLevels;
  int base_faces = 0;
  double step = 0, psnr = 0;
  std::string transform = "butterfly-normal", param = "shape-preserving", update = "none";
  int geometric = stream::kDefaultGeometricLevels;
  int stretch_iterations = stream::kDefaultStretchIterations;
  double stretch_threshold = stream::kDefaultStretchThreshold;
  FidelityOptions fidelity = stream::default_fidelity();
  unsigned chunk_vertices = 0;
  int zstd_level = stream::kDefaultZstdLevel;
  int coefficient_coding = stream::WriterOptions{}.coefficient_coding;
  int base_bits = 0;  // 0: stream::base_bits_for_step
  int coarse_base_bits = stream::kDefaultCoarseBaseBits;
  std::string base_method = "edgebreaker";
  int threads = 0;  // 0: all cores
  bool json = false;
  int format = 1;          // major version written
  uint64_t max_bytes = 0;  // format 2: cut at the last refinement point within this size
  std::string plane_gains = "measured";  // format 2: the units' order (LayeredOptions)
  unsigned regions = 1;                  // format 2: face groups per unit (view-dependent streams)
};

int run_encode(const EncodeArgs& a) {
  EncodeMeshOptions o;
  o.base_faces = a.base_faces;
  o.geometric_levels = a.geometric;
  o.stretch_iterations = a.stretch_iterations;
  o.stretch_threshold = a.stretch_threshold;
  o.fidelity = a.fidelity;
  o.psnr = a.psnr;
  o.stream.levels = a.levels;
  // The measured best setting for each step: tangential step 2x the normal one, deadzone 0.2.
  o.stream.quantization =
      wavelet::recommended_quantization(a.step > 0 ? a.step : o.stream.quantization.step);
  o.stream.transform = a.transform == "linear"             ? WaveletTransform::kLinear
                       : a.transform == "butterfly"        ? WaveletTransform::kButterfly
                       : a.transform == "butterfly-normal" ? WaveletTransform::kButterflyNormal
                       : a.transform == "loop-crease"      ? WaveletTransform::kLoopCrease
                       : a.transform == "butterfly-normal-crease"
                           ? WaveletTransform::kButterflyNormalCrease
                           : WaveletTransform::kLoop;
  o.stream.update = a.update == "edge-eighth"   ? WaveletUpdate::kEdgeEighth
                    : a.update == "loop-vertex" ? WaveletUpdate::kLoopVertex
                                                : WaveletUpdate::kNone;
  if (!is_valid_wavelet_pair(o.stream.transform, o.stream.update)) {  // before the slow stages
    return report_error(Status(StatusCode::kInvalidArgument,
                               "--update " + a.update + " does not go with --transform " +
                                   a.transform +
                                   " (loop-vertex needs loop; butterfly-normal and the crease "
                                   "transforms take none)"));
  }
  o.weights = a.param == "harmonic"     ? param::Weights::kHarmonic
              : a.param == "mean-value" ? param::Weights::kMeanValue
                                        : param::Weights::kShapePreserving;
  o.stream.writer.max_vertices_per_chunk = a.chunk_vertices;
  o.stream.writer.zstd_level = a.zstd_level;
  o.stream.writer.coefficient_coding = static_cast<uint8_t>(a.coefficient_coding);
  o.stream.writer.format_major = static_cast<uint8_t>(a.format);
  o.stream.writer.layered.max_bytes = a.max_bytes;
  o.stream.writer.layered.measured_plane_gains = a.plane_gains == "measured";
  o.stream.writer.layered.regions = a.regions;
  o.stream.writer.layered.region_index = a.regions > 1;  // one group per chunk, rIDX after BASE
  if ((a.max_bytes || a.regions != 1) && a.format != 2) {
    return report_error(Status(StatusCode::kInvalidArgument,
                               "--bytes and --regions cut or split a format 2 stream: add "
                               "--format 2"));
  }
  o.base_coder.quantization_bits = a.base_bits;
  o.coarse_base_bits = a.coarse_base_bits;
  o.base_coder.method = a.base_method == "sequential" ? stream::DracoMethod::kSequential
                                                      : stream::DracoMethod::kEdgebreaker;

  o.threads = a.threads;
  const bool tty = isatty(STDERR_FILENO) && !a.json;
  ProgressFunction progress;
  EncodeProgress display;
  if (tty) {
    progress = display.stages();
    o.step_progress = display.steps();
  }
  Result<MeshEncoding> r = stream::encode_mesh_file(a.in, a.out, o, progress);
  if (tty && !r.is_ok()) std::fprintf(stderr, "\n");
  if (!r.is_ok()) return report_error(r.status());
  const MeshEncoding& e = r.value();
  const auto& st = e.stream.stats;
  const size_t finest_faces = e.decoded_base.triangles.size() << (2 * e.levels);
  if (a.json) {
    nlohmann::json levels = nlohmann::json::array();
    for (size_t j = 0; j < st.level_bytes.size(); ++j) {
      levels.push_back({{"level", j},
                        {"vertices", e.stream.reconstruction[j].size()},
                        {"faces", e.decoded_base.triangles.size() << (2 * j)},
                        {"chunk_bytes", st.level_bytes[j]},
                        {"packed_bytes", st.level_packed_bytes[j]},
                        {"zero_run_parts", st.level_zero_run_parts[j]}});
    }
    const StageSeconds& s = e.seconds;
    nlohmann::json j = {
        {"input", a.in},
        {"output", a.out},
        {"input_vertices", e.input_vertices},
        {"input_faces", e.input_faces},
        {"base_vertices", e.decoded_base.positions.size()},
        {"base_faces", e.decoded_base.triangles.size()},
        {"base_bits", e.base_bits},
        {"levels", e.levels},
        {"finest_faces", finest_faces},
        {"transform", a.transform},
        {"update", a.update},
        {"coefficient_coding", a.coefficient_coding},
        {"bytes", e.stream.bytes.size()},
        {"bits_per_input_vertex", 8.0 * e.stream.bytes.size() / e.input_vertices},
        {"header_bytes", st.preamble_and_header_bytes},
        {"format", a.format},
        {"refinement_points", st.refinement_points},
        {"layer_coded_bytes", st.layer_coded_bytes},
        {"layer_entropy_bytes", st.layer_entropy_bytes},
        {"region_index_bytes", st.region_index_bytes},
        {"complete_bytes", a.format == 2 ? st.complete_bytes : e.stream.bytes.size()},
        {"level_sizes", levels},
        {"repairs", repairs_json(e.repairs)},
        {"base_domain", domain_components_json(e.domain_components)},
        {"fidelity_sites", e.fidelity_sites},
        {"seconds",
         {{"read", s.read},
          {"base_domain", s.base_domain},
          {"base_coding", s.base_coding},
          {"remesh", s.remesh},
          {"closed_loop", s.closed_loop},
          {"entropy", s.entropy},
          {"write", s.write}}}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << a.in << " -> " << a.out << ": " << e.stream.bytes.size() << " bytes ("
              << 8.0 * e.stream.bytes.size() / e.input_vertices << " bits per input vertex), base "
              << e.decoded_base.triangles.size() << " faces, " << e.levels << " levels, finest "
              << finest_faces << " faces";
    if (a.format == 2) {
      std::cout << ", " << st.refinement_points.size() << " refinement points";
      if (st.complete_bytes != e.stream.bytes.size())
        std::cout << " (cut from " << st.complete_bytes << " bytes)";
    }
    std::cout << "\n";
    if (e.repairs.changed()) std::cout << "repaired: " << repair_summary(e.repairs) << "\n";
    const std::string domain = domain_components_summary(e.domain_components);
    if (!domain.empty()) std::cout << domain << "\n";
  }
  return 0;
}

void setup_encode(CLI::App& app) {
  auto a = std::make_shared<EncodeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "encode",
      "Encode a mesh into a progressive Semiwave stream (.swv): base domain, remesh, "
      "subdivision wavelets, Draco base mesh, zstd coefficient layers");
  cmd->add_option("IN", a->in, "input mesh (.obj .off .ply .stl)")->required();
  cmd->add_option("OUT", a->out, "output stream (.swv)")->required();
  cmd->add_option("--levels", a->levels,
                  "refinement levels J (0..12; -1: from the input's and the base's face counts)")
      ->check(CLI::Range(-1, 12))
      ->capture_default_str();
  cmd->add_option("--base-faces", a->base_faces, "target base mesh faces (0: automatic)")
      ->check(CLI::NonNegativeNumber);
  auto* step =
      cmd->add_option("--step", a->step, "normal quantization step, relative to the bbox diagonal")
          ->check(CLI::PositiveNumber);
  cmd->add_option("--psnr", a->psnr, "target PSNR in dB (sets the step)")
      ->check(CLI::PositiveNumber)
      ->excludes(step);
  cmd->add_option("--transform", a->transform, "wavelet transform")
      ->check(CLI::IsMember({"loop", "butterfly", "linear", "butterfly-normal", "loop-crease",
                             "butterfly-normal-crease"}));
  cmd->add_option("--update", a->update, "lifting update step")
      ->check(CLI::IsMember({"none", "edge-eighth", "loop-vertex"}));
  cmd->add_option("--param", a->param, "parameterization weights")
      ->check(CLI::IsMember({"shape-preserving", "harmonic", "mean-value"}));
  add_fidelity_options(cmd, &a->fidelity);
  cmd->add_option("--stretch-iterations", a->stretch_iterations,
                  "remesh: re-weighted solves relaxing each geometric level's maps towards least "
                  "stretch (0: Floater's maps as they are)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--stretch-threshold", a->stretch_threshold,
                  "remesh: relax only maps whose scale-free L2 stretch exceeds this")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--geometric", a->geometric,
                  "levels sampled geometrically (remesh; capped at --levels)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--chunk-vertices", a->chunk_vertices,
                  "split levels into chunks of at most this many new vertices (0: one per level)");
  cmd->add_option("--zstd-level", a->zstd_level, "zstd level")->check(CLI::Range(1, 22));
  cmd->add_option("--coefficient-coding", a->coefficient_coding,
                  "0: planar varints in every part; 1: per part the smaller of planar and "
                  "zero runs")
      ->check(CLI::Range(0, 1))
      ->capture_default_str();
  cmd->add_option("--base-bits", a->base_bits,
                  "Draco position bits of the base mesh (0: from the step, 8..16)")
      ->check(CLI::Range(0, stream::kMaxBaseQuantizationBits))
      ->capture_default_str();
  cmd->add_option("--coarse-base-bits", a->coarse_base_bits,
                  "format 2 without --regions: Draco codes the base with this many bits and base "
                  "units refine it to --base-bits' (0: no base units)")
      ->check(CLI::Range(0, stream::kMaxBaseQuantizationBits))
      ->capture_default_str();
  cmd->add_option("--base-method", a->base_method, "Draco connectivity coder of the base mesh")
      ->check(CLI::IsMember({"edgebreaker", "sequential"}));
  cmd->add_option("--format", a->format,
                  "major format version: 1 (a chunk group per level) or 2 (bit-plane layers "
                  "across levels, a refinement point every few percent of the bytes)")
      ->check(CLI::Range(1, 2))
      ->capture_default_str();
  cmd->add_option("--bytes", a->max_bytes,
                  "format 2: end the stream at its last refinement point within N bytes")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--plane-gains", a->plane_gains,
                  "format 2: order the bit-plane units by each plane's distortion decrease "
                  "measured by synthesis, or by the linear estimate from the levels' basis "
                  "energy")
      ->check(CLI::IsMember({"measured", "linear"}))
      ->capture_default_str();
  cmd->add_option("--regions", a->regions,
                  "format 2: split every unit into this many groups of base faces, one group "
                  "per chunk, with a region index after the base mesh, so a viewer can fetch "
                  "and refine only the regions it sees (semiwave decode --region); 8 fetches "
                  "the fewest bytes for 10 % regions on the dev meshes (README)")
      ->check(CLI::Range(1, 65535));
  cmd->add_option("--threads", a->threads,
                  "encoder threads (0: all cores); the stream is the same for every count")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  cmd->add_flag("--json", a->json, "print sizes and per-stage timings as JSON");
  cmd->callback([a] { exit_code() = run_encode(*a); });
}

}  // namespace

SEMIWAVE_REGISTER_COMMAND("encode", setup_encode);

}  // namespace semiwave::cli
