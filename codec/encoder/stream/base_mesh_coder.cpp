#include "codec/encoder/stream/base_mesh_coder.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "codec/decoder/draco_base_mesh.h"
#include "format/layered_chunks.h"

namespace semiwave::stream {

Result<CodedBaseMesh> encode_base_mesh(const TriMesh& base, const BaseMeshCoderOptions& options) {
  if (options.quantization_bits > kMaxBaseQuantizationBits) {
    return Status(StatusCode::kInvalidArgument, "base mesh position bits must be at most " +
                                                    std::to_string(kMaxBaseQuantizationBits) +
                                                    " (Draco decodes to floats), got " +
                                                    std::to_string(options.quantization_bits));
  }
  DracoEncodeSettings settings;
  settings.quantization_bits = options.quantization_bits;
  settings.speed = options.speed;
  settings.method = options.method;
  Result<std::vector<uint8_t>> bytes = draco_encode_mesh(base, settings);
  if (!bytes.is_ok()) return bytes.status();
  CodedBaseMesh out;
  out.draco_bytes = std::move(bytes).value();
  // The decoder's own function: the encoder sees exactly what a decoder will.
  Result<TriMesh> decoded =
      decoder::decode_draco_base_mesh(out.draco_bytes.data(), out.draco_bytes.size());
  if (!decoded.is_ok()) {
    return Status(StatusCode::kInternal,
                  "Draco cannot decode its own base mesh: " + decoded.status().message());
  }
  out.decoded = std::move(decoded).value();
  if (out.decoded.positions.size() != base.positions.size() ||
      out.decoded.triangles.size() != base.triangles.size()) {
    return Status(StatusCode::kInvalidMesh,
                  "Draco changed the base mesh's size (" + std::to_string(base.positions.size()) +
                      " -> " + std::to_string(out.decoded.positions.size()) + " vertices, " +
                      std::to_string(base.triangles.size()) + " -> " +
                      std::to_string(out.decoded.triangles.size()) +
                      " faces): the base must be a clean manifold mesh");
  }
  return out;
}

Result<BaseRefinement> code_coarse_base(const TriMesh& base, const BaseMeshCoderOptions& coder,
                                        int bits, CodedBaseMesh* full) {
  BaseMeshCoderOptions coarse_coder = coder;
  coarse_coder.quantization_bits = bits;
  Result<CodedBaseMesh> coarse = encode_base_mesh(base, coarse_coder);
  if (!coarse.is_ok()) return coarse.status();
  if (coarse.value().decoded.triangles != full->decoded.triangles ||
      coarse.value().decoded.positions.size() != full->decoded.positions.size()) {
    return Status(StatusCode::kInternal,
                  "base mesh: Draco ordered the " + std::to_string(bits) + "-bit base differently");
  }
  const BoundingBox box = bounding_box(base.positions);
  const Vec3 size = box.max - box.min;
  BaseRefinement r;
  r.step = std::max({size.x, size.y, size.z}) / (std::ldexp(1.0, coder.quantization_bits) - 1.0);
  r.coarse = coarse.value().decoded.positions;
  r.q.steps = {r.step, r.step};
  const size_t n = r.coarse.size();
  r.q.normal.resize(n);
  r.q.tangent.resize(n);
  r.q.bitangent.resize(n);
  for (size_t v = 0; v < n; ++v) {
    const Vec3 d = (full->decoded.positions[v] - r.coarse[v]) * (1.0 / r.step);
    r.q.normal[v] = static_cast<int32_t>(std::lround(d.x));
    r.q.tangent[v] = static_cast<int32_t>(std::lround(d.y));
    r.q.bitangent[v] = static_cast<int32_t>(std::lround(d.z));
    full->decoded.positions[v] = {
        format::refined_base_coordinate(r.coarse[v].x, 2 * r.q.normal[v], r.step),
        format::refined_base_coordinate(r.coarse[v].y, 2 * r.q.tangent[v], r.step),
        format::refined_base_coordinate(r.coarse[v].z, 2 * r.q.bitangent[v], r.step)};
  }
  full->draco_bytes = std::move(coarse.value().draco_bytes);
  return r;
}

}  // namespace semiwave::stream
