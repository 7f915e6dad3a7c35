#include "codec/encoder/stream/encode_mesh.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <optional>

#include "codec/common/semi_regular.h"
#include "codec/encoder/base_domain/base_domain.h"
#include "codec/encoder/base_domain/component_domains.h"
#include "codec/encoder/base_domain/surface_locator.h"
#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/mesh/mesh_repair.h"
#include "codec/encoder/metric/surface_distance.h"
#include "codec/encoder/remesh/base_correspondence.h"
#include "codec/encoder/remesh/remesh.h"
#include "codec/encoder/wavelet/analysis.h"
#include "codec/encoder/wavelet/quantize.h"

namespace semiwave::stream {
namespace {

constexpr int kStages = 5;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Format 2.0's base units (EncodeMeshOptions::coarse_base_bits): plain streams only, ordered by
// measured plane gains, without a lifting update (whose closed loop recodes the base).
bool wants_base_units(const EncodeMeshOptions& options, const StreamOptions& stream,
                      const BaseMeshCoderOptions& coder) {
  const LayeredOptions& layered = stream.writer.layered;
  return stream.writer.format_major == format::kLayeredMajorVersion && !layered.region_index &&
         layered.measured_plane_gains && stream.update == WaveletUpdate::kNone &&
         options.coarse_base_bits > 0 && options.coarse_base_bits < coder.quantization_bits;
}

}  // namespace

int base_bits_for_step(double step) {
  if (!(step > 0) || !std::isfinite(step)) return 16;
  const int bits = static_cast<int>(std::ceil(std::log2(1.0 / step))) - 1;
  return std::clamp(bits, 8, 16);
}

bool has_identity_component(const BaseDomain& domain) {
  return std::any_of(domain.components.begin(), domain.components.end(),
                     [](const ComponentDomain& c) { return c.path == DomainPath::kIdentity; });
}

int levels_for_mesh(size_t input_faces, size_t base_faces) {
  if (base_faces >= input_faces) return 1;  // the input is its own base (identity fallback)
  auto finest = [&](int j) { return uint64_t{base_faces} << (2 * j); };
  auto smallest_with = [&](uint64_t per_input_face) {
    int j = 1;
    while (j < kMaxAutomaticLevels && finest(j) < per_input_face * uint64_t{input_faces}) ++j;
    return j;
  };
  const int wanted = smallest_with(kFinestFacesPerInputFace);
  const int needed = smallest_with(kMinFinestFacesPerInputFace);
  int affordable = 1;
  while (affordable < kMaxAutomaticLevels && finest(affordable + 1) <= kMaxAutomaticFinestFaces) {
    ++affordable;
  }
  int j = std::min(wanted, std::max(needed, affordable));
  while (j < kMaxStreamLevels && finest(j) < input_faces &&
         finest(j + 1) <= kMaxDecodableFinestFaces) {
    ++j;
  }
  return j;
}

double remesh_rms_to_input(const TriMesh& input, const TriMesh& remesh, double diagonal) {
  const std::vector<Vec3> points = area_uniform_samples(input, kRemeshErrorSamples, 1);
  if (points.empty() || !(diagonal > 0)) return 0;
  const std::vector<double> d = point_distances(remesh, points);
  double sum = 0;
  for (double x : d) sum += x * x;
  return std::sqrt(sum / static_cast<double>(d.size())) / diagonal;
}

int automatic_base_faces(size_t input_faces) {
  const double over_deepest =
      static_cast<double>(input_faces) / std::ldexp(1.0, 2 * kMaxLevelsOverAutomaticBase);
  if (over_deepest <= static_cast<double>(kAutomaticBaseFaces)) return 0;
  return static_cast<int>(std::ceil(kBaseFacesMargin * over_deepest));
}

FidelityOptions default_fidelity() {
  FidelityOptions f;
  f.rounds = kDefaultFidelityRounds;
  f.decimation_spacing = kDefaultDecimationSpacing;
  f.flip_ratio = kDefaultFlipRatio;
  f.flip_least_gain = kDefaultFlipLeastGain;
  f.flip_passes = kDefaultFlipPasses;
  return f;
}

Result<BaseDomain> build_encoder_domain(const TriMesh& input, const EncodeMeshOptions& options) {
  BaseDomainOptions domain_options;
  domain_options.target_base_faces =
      options.base_faces > 0 ? options.base_faces : automatic_base_faces(input.triangles.size());
  domain_options.weights = options.weights;
  domain_options.fidelity = options.fidelity;
  domain_options.parallel = {options.threads, options.step_progress};
  return build_base_domain_for_any_mesh(input, domain_options);
}

Result<PreparedMesh> prepare_mesh(const TriMesh& input, const EncodeMeshOptions& options,
                                  const ProgressFunction& progress) {
  if (progress) progress("base domain", 1, kStages);
  const auto t0 = std::chrono::steady_clock::now();
  Result<BaseDomain> domain = build_encoder_domain(input, options);
  if (!domain.is_ok()) return domain.status();
  const double domain_seconds = seconds_since(t0);
  Result<PreparedMesh> prepared = prepare_mesh(input, domain.value(), options, progress);
  if (prepared.is_ok()) prepared.value().seconds.base_domain = domain_seconds;
  return prepared;
}

Result<PreparedMesh> prepare_mesh(const TriMesh& input, const BaseDomain& d,
                                  const EncodeMeshOptions& options,
                                  const ProgressFunction& progress) {
  auto stage = [&](const char* name, int index) {
    if (progress) progress(name, index, kStages);
  };
  PreparedMesh out;
  out.base_domain_stages = d.seconds;
  out.domain_components = d.components;
  out.fidelity_sites = d.stats.fidelity_sites;

  stage("base mesh (Draco)", 2);
  auto t0 = std::chrono::steady_clock::now();
  BaseMeshCoderOptions coder = options.base_coder;
  if (coder.quantization_bits == 0) {
    coder.quantization_bits = base_bits_for_step(options.stream.quantization.step);
    if (has_identity_component(d)) {
      coder.quantization_bits = std::min(16, coder.quantization_bits + kIdentityBaseExtraBits);
    }
  }
  out.base_bits = coder.quantization_bits;
  // Draco moves each coordinate by at most half a cell of (2^bits - 1) cells over the base's
  // largest extent, so each vertex by at most sqrt(3)/2 of a cell (< diagonal / (2^bits - 1)),
  // and then stores it as a float: a few float ulps more (they dominate past ~20 bits, where
  // --base-bits 24 used to fail the match).
  auto draco_tolerance = [&](const TriMesh& mesh) {
    const BoundingBox box = bounding_box(mesh.positions);
    const double magnitude =
        std::max({std::abs(box.min.x), std::abs(box.min.y), std::abs(box.min.z),
                  std::abs(box.max.x), std::abs(box.max.y), std::abs(box.max.z)});
    return box.diagonal() / (std::ldexp(1.0, coder.quantization_bits) - 1.0) +
           8.0 * magnitude * std::numeric_limits<float>::epsilon();
  };
  Result<CodedBaseMesh> coded = encode_base_mesh(d.base, coder);
  if (!coded.is_ok()) return coded.status();
  Result<BaseFaceMap> face_map =
      match_base_meshes(d.base, coded.value().decoded, draco_tolerance(d.base));
  if (!face_map.is_ok()) return face_map.status();
  out.seconds.base_coding = seconds_since(t0);

  stage("remesh", 3);
  t0 = std::chrono::steady_clock::now();
  StreamOptions stream_options = options.stream;
  stream_options.writer.layered.threads = options.threads;
  stream_options.writer.threads = options.threads;
  if (stream_options.levels == kAutomaticLevels) {
    stream_options.levels =
        levels_for_mesh(input.triangles.size(), coded.value().decoded.triangles.size());
  }
  const SurfaceLocator locator(d);
  RemeshOptions remesh_options;
  remesh_options.geometric_levels = std::min(options.geometric_levels, stream_options.levels);
  remesh_options.stretch_iterations = options.stretch_iterations;
  remesh_options.stretch_threshold = options.stretch_threshold;
  remesh_options.parallel = {options.threads, options.step_progress};
  // The remesh over a decoded base (its order is the hierarchy's) that stands for the domain
  // through `map`.
  std::optional<SemiRegularHierarchy> last_hierarchy;  // remesh_over's, for the level rule
  auto remesh_over = [&](const TriMesh& base, const BaseFaceMap& map) -> Result<Remesh> {
    auto hierarchy = SemiRegularHierarchy::build(static_cast<uint32_t>(base.positions.size()),
                                                 base.triangles, stream_options.levels);
    if (!hierarchy.is_ok()) return hierarchy.status();
    Result<Remesh> r = remesh(d, locator, hierarchy.value(), map, remesh_options);
    last_hierarchy = std::move(hierarchy).value();
    return r;
  };
  Result<Remesh> remeshed = remesh_over(coded.value().decoded, face_map.value());
  if (!remeshed.is_ok()) return remeshed.status();
  if (options.stream.levels == kAutomaticLevels) {
    // One level more where the remesh, not the quantizer, would bound the distance (encode_mesh.h
    // kRemeshErrorPerStep).
    out.rule_levels = stream_options.levels;
    const uint64_t next_faces = uint64_t{coded.value().decoded.triangles.size()}
                                << (2 * (stream_options.levels + 1));
    if (stream_options.levels < kMaxStreamLevels && next_faces <= kMaxStepLevelFinestFaces) {
      const double diagonal = bounding_box(input.positions).diagonal();
      const double bound = kRemeshErrorPerStep * options.stream.quantization.step;
      // Level J - 1 first (a quarter of the faces in the distance's tree): when it is already
      // within the bound, level J, which refines it on the same surface, is too.
      const bool coarser_within =
          stream_options.levels >= 2 &&
          remesh_rms_to_input(
              input, remesh_level(remeshed.value(), *last_hierarchy, stream_options.levels - 1),
              diagonal) <= bound;
      if (!coarser_within) {
        out.rule_remesh_rms = remesh_rms_to_input(
            input, remesh_level(remeshed.value(), *last_hierarchy, stream_options.levels),
            diagonal);
      }
      if (out.rule_remesh_rms > bound) {
        ++stream_options.levels;
        remesh_options.geometric_levels = std::min(options.geometric_levels, stream_options.levels);
        remeshed = remesh_over(coded.value().decoded, face_map.value());
        if (!remeshed.is_ok()) return remeshed.status();
      }
    }
  }
  out.seconds.remesh = seconds_since(t0);

  if (stream_options.update == WaveletUpdate::kEdgeEighth) {
    // The closed loop with this update starts from the open-loop analysis's coarsest level
    // (closed_loop.h): that is the base Draco must code, not the sites (coded from the sites,
    // bunny00's decoded mesh ended 0.15 diagonals outside the input). Draco reorders it
    // again, so the remesh is redone over the new order (the same surface points).
    t0 = std::chrono::steady_clock::now();
    const TriMesh& first = coded.value().decoded;
    auto hierarchy = SemiRegularHierarchy::build(static_cast<uint32_t>(first.positions.size()),
                                                 first.triangles, stream_options.levels);
    if (!hierarchy.is_ok()) return hierarchy.status();
    auto lowpass = wavelet::analyze(stream_options.transform, stream_options.update,
                                    hierarchy.value(), remeshed.value().positions);
    if (!lowpass.is_ok()) return lowpass.status();
    const TriMesh open_loop_base{std::move(lowpass.value().coarse[0]), first.triangles};
    Result<CodedBaseMesh> recoded = encode_base_mesh(open_loop_base, coder);
    if (!recoded.is_ok()) return recoded.status();
    Result<BaseFaceMap> to_first =
        match_base_meshes(open_loop_base, recoded.value().decoded, draco_tolerance(open_loop_base));
    if (!to_first.is_ok()) return to_first.status();
    out.seconds.base_coding += seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    remeshed =
        remesh_over(recoded.value().decoded, compose_face_maps(to_first.value(), face_map.value()));
    if (!remeshed.is_ok()) return remeshed.status();
    coded = std::move(recoded);
    out.seconds.remesh += seconds_since(t0);
  }
  if (wants_base_units(options, stream_options, coder)) {
    t0 = std::chrono::steady_clock::now();
    // Draco may refuse the coarse base (vertices merged) or order it otherwise: then the base
    // stays whole, as with coarse_base_bits 0.
    Result<BaseRefinement> refinement =
        code_coarse_base(d.base, coder, options.coarse_base_bits, &coded.value());
    if (refinement.is_ok()) out.stream_input.base_refinement = std::move(refinement).value();
    out.seconds.base_coding += seconds_since(t0);
  }
  out.stream_input.base = std::move(coded).value();
  out.stream_input.target = std::move(remeshed.value().positions);
  out.stream_input.bbox = bounding_box(input.positions);
  out.stream_input.options = stream_options;
  return out;
}

Result<MeshEncoding> encode_mesh(const TriMesh& input, const EncodeMeshOptions& options,
                                 const ProgressFunction& progress) {
  // The step decides the base mesh's Draco bits, so resolve a PSNR target first.
  EncodeMeshOptions resolved = options;
  if (options.psnr > 0) {
    resolved.stream.quantization.step =
        wavelet::step_for_psnr(options.psnr, options.stream.quantization.deadzone);
  }
  Result<PreparedMesh> prepared = prepare_mesh(input, resolved, progress);
  if (!prepared.is_ok()) return prepared.status();
  MeshEncoding out;
  out.input_vertices = input.positions.size();
  out.input_faces = input.triangles.size();
  out.seconds = prepared.value().seconds;
  out.domain_components = prepared.value().domain_components;
  out.fidelity_sites = prepared.value().fidelity_sites;
  out.base_bits = prepared.value().base_bits;
  out.levels = prepared.value().stream_input.options.levels;

  if (progress) progress("wavelets + stream", 4, kStages);
  StreamInput& stream_input = prepared.value().stream_input;
  Result<EncodedStream> encoded = encode_stream(stream_input);
  if (!encoded.is_ok()) return encoded.status();
  out.stream = std::move(encoded).value();
  out.seconds.closed_loop = out.stream.stats.closed_loop_seconds;
  out.seconds.entropy = out.stream.stats.entropy_seconds;
  out.decoded_base = std::move(stream_input.base.decoded);
  return out;
}

Result<MeshEncoding> encode_mesh_file(const std::string& input_path, const std::string& output_path,
                                      const EncodeMeshOptions& options,
                                      const ProgressFunction& progress) {
  if (progress) progress("read", 0, kStages);
  auto t0 = std::chrono::steady_clock::now();
  RepairReport repairs;
  Result<TriMesh> input = read_mesh_for_codec(input_path, nullptr, &repairs);
  if (!input.is_ok()) return input.status();
  const double read_seconds = seconds_since(t0);
  Result<MeshEncoding> encoded = encode_mesh(input.value(), options, progress);
  if (!encoded.is_ok()) return encoded.status();
  MeshEncoding& e = encoded.value();
  e.seconds.read = read_seconds;
  e.repairs = repairs;
  if (!output_path.empty()) {
    t0 = std::chrono::steady_clock::now();
    std::ofstream out(output_path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(e.stream.bytes.data()),
              static_cast<std::streamsize>(e.stream.bytes.size()));
    out.close();
    if (!out) return Status(StatusCode::kIoError, "cannot write '" + output_path + "'");
    e.seconds.write = seconds_since(t0);
  }
  if (progress) progress("done", kStages, kStages);
  return encoded;
}

}  // namespace semiwave::stream
