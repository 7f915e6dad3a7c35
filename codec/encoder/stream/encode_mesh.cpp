#include "codec/encoder/stream/encode_mesh.h"

#include <chrono>
#include <cmath>
#include <fstream>

#include "codec/common/semi_regular.h"
#include "codec/encoder/base_domain/base_domain.h"
#include "codec/encoder/base_domain/surface_locator.h"
#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/remesh/base_correspondence.h"
#include "codec/encoder/remesh/remesh.h"
#include "codec/encoder/wavelet/quantize.h"

namespace semiwave::stream {
namespace {

constexpr int kStages = 5;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Result<PreparedMesh> prepare_mesh(const TriMesh& input, const EncodeMeshOptions& options,
                                  const ProgressFunction& progress) {
  auto stage = [&](const char* name, int index) {
    if (progress) progress(name, index, kStages);
  };
  PreparedMesh out;

  stage("base domain", 1);
  auto t0 = std::chrono::steady_clock::now();
  BaseDomainOptions domain_options;
  domain_options.target_base_faces = options.base_faces;
  domain_options.weights = options.weights;
  Result<BaseDomain> domain = build_base_domain(input, domain_options);
  if (!domain.is_ok()) return domain.status();
  const BaseDomain& d = domain.value();
  out.seconds.base_domain = seconds_since(t0);
  out.base_domain_stages = d.seconds;

  stage("base mesh (Draco)", 2);
  t0 = std::chrono::steady_clock::now();
  Result<CodedBaseMesh> coded = encode_base_mesh(d.base, options.base_coder);
  if (!coded.is_ok()) return coded.status();
  // Draco moves each coordinate by at most half a cell of (2^bits - 1) cells over the base's
  // largest extent, so each vertex by at most sqrt(3)/2 of a cell (< diagonal / (2^bits - 1)).
  const BoundingBox base_box = bounding_box(d.base.positions);
  const double tolerance =
      base_box.diagonal() / (std::ldexp(1.0, options.base_coder.quantization_bits) - 1.0);
  Result<BaseFaceMap> face_map = match_base_meshes(d.base, coded.value().decoded, tolerance);
  if (!face_map.is_ok()) return face_map.status();
  out.seconds.base_coding = seconds_since(t0);

  stage("remesh", 3);
  t0 = std::chrono::steady_clock::now();
  const TriMesh& base = coded.value().decoded;
  auto hierarchy = SemiRegularHierarchy::build(static_cast<uint32_t>(base.positions.size()),
                                               base.triangles, options.stream.levels);
  if (!hierarchy.is_ok()) return hierarchy.status();
  const SurfaceLocator locator(d);
  RemeshOptions remesh_options;
  remesh_options.geometric_levels = options.geometric_levels;
  Result<Remesh> remeshed = remesh(d, locator, hierarchy.value(), face_map.value(), remesh_options);
  if (!remeshed.is_ok()) return remeshed.status();
  out.seconds.remesh = seconds_since(t0);

  out.stream_input.base = std::move(coded).value();
  out.stream_input.target = std::move(remeshed.value().positions);
  out.stream_input.bbox = bounding_box(input.positions);
  out.stream_input.options = options.stream;
  return out;
}

Result<MeshEncoding> encode_mesh(const TriMesh& input, const EncodeMeshOptions& options,
                                 const ProgressFunction& progress) {
  Result<PreparedMesh> prepared = prepare_mesh(input, options, progress);
  if (!prepared.is_ok()) return prepared.status();
  MeshEncoding out;
  out.input_vertices = input.positions.size();
  out.input_faces = input.triangles.size();
  out.seconds = prepared.value().seconds;

  if (progress) progress("wavelets + stream", 4, kStages);
  StreamInput& stream_input = prepared.value().stream_input;
  if (options.psnr > 0)
    stream_input.options.quantization.step =
        wavelet::step_for_psnr(options.psnr, stream_input.options.quantization.deadzone);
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
  Result<TriMesh> input = read_mesh(input_path);
  if (!input.is_ok()) return input.status();
  const double read_seconds = seconds_since(t0);
  Result<MeshEncoding> encoded = encode_mesh(input.value(), options, progress);
  if (!encoded.is_ok()) return encoded.status();
  MeshEncoding& e = encoded.value();
  e.seconds.read = read_seconds;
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
