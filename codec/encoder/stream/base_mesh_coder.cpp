#include "codec/encoder/stream/base_mesh_coder.h"

#include <string>
#include <utility>

#include "codec/decoder/draco_base_mesh.h"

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

}  // namespace semiwave::stream
