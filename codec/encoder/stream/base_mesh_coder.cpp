#include "codec/encoder/stream/base_mesh_coder.h"

#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

#include <string>

#include "codec/decoder/draco_base_mesh.h"

namespace semiwave::stream {

Result<CodedBaseMesh> encode_base_mesh(const TriMesh& base, const BaseMeshCoderOptions& options) {
  if (options.quantization_bits < 1 || options.quantization_bits > 30) {
    return Status(StatusCode::kInvalidArgument, "Draco quantization bits must be in 1..30, got " +
                                                    std::to_string(options.quantization_bits));
  }
  if (options.speed < 0 || options.speed > 10) {
    return Status(StatusCode::kInvalidArgument,
                  "Draco speed must be in 0..10, got " + std::to_string(options.speed));
  }
  if (base.positions.empty() || base.triangles.empty()) {
    return Status(StatusCode::kInvalidMesh, "base mesh coder: empty base mesh");
  }
  const auto vertex_count = static_cast<uint32_t>(base.positions.size());
  draco::Mesh mesh;
  mesh.set_num_points(vertex_count);
  draco::GeometryAttribute position;
  position.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false,
                sizeof(float) * 3, 0);
  const int id = mesh.AddAttribute(position, /*identity_mapping=*/true, vertex_count);
  draco::PointAttribute* attribute = mesh.attribute(id);
  for (uint32_t v = 0; v < vertex_count; ++v) {
    const Vec3& p = base.positions[v];
    const float xyz[3] = {static_cast<float>(p.x), static_cast<float>(p.y),
                          static_cast<float>(p.z)};
    attribute->SetAttributeValue(draco::AttributeValueIndex(v), xyz);
  }
  mesh.SetNumFaces(base.triangles.size());
  for (size_t f = 0; f < base.triangles.size(); ++f) {
    const Triangle& t = base.triangles[f];
    for (uint32_t i : t) {
      if (i >= vertex_count) {
        return Status(StatusCode::kInvalidMesh,
                      "base mesh coder: triangle " + std::to_string(f) + " index out of range");
      }
    }
    mesh.SetFace(draco::FaceIndex(static_cast<uint32_t>(f)),
                 {draco::PointIndex(t[0]), draco::PointIndex(t[1]), draco::PointIndex(t[2])});
  }
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, options.quantization_bits);
  encoder.SetSpeedOptions(options.speed, options.speed);
  encoder.SetEncodingMethod(options.method == DracoMethod::kEdgebreaker
                                ? draco::MESH_EDGEBREAKER_ENCODING
                                : draco::MESH_SEQUENTIAL_ENCODING);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeMeshToBuffer(mesh, &buffer);
  if (!status.ok()) {
    return Status(StatusCode::kInvalidMesh,
                  std::string("Draco refused the base mesh: ") + status.error_msg());
  }
  CodedBaseMesh out;
  out.draco_bytes.assign(buffer.data(), buffer.data() + buffer.size());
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
