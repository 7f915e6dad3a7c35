#include "codec/encoder/stream/draco_encode.h"

#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

#include <string>

namespace semiwave::stream {

Result<std::vector<uint8_t>> draco_encode_mesh(const TriMesh& mesh,
                                               const DracoEncodeSettings& settings) {
  if (settings.quantization_bits < 1 || settings.quantization_bits > 30) {
    return Status(StatusCode::kInvalidArgument, "Draco quantization bits must be in 1..30, got " +
                                                    std::to_string(settings.quantization_bits));
  }
  if (settings.speed < 0 || settings.speed > 10) {
    return Status(StatusCode::kInvalidArgument,
                  "Draco speed must be in 0..10, got " + std::to_string(settings.speed));
  }
  if (mesh.positions.empty() || mesh.triangles.empty()) {
    return Status(StatusCode::kInvalidMesh, "Draco: empty mesh");
  }
  const auto vertex_count = static_cast<uint32_t>(mesh.positions.size());
  draco::Mesh dm;
  dm.set_num_points(vertex_count);
  draco::GeometryAttribute position;
  position.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false,
                sizeof(float) * 3, 0);
  const int id = dm.AddAttribute(position, /*identity_mapping=*/true, vertex_count);
  draco::PointAttribute* attribute = dm.attribute(id);
  for (uint32_t v = 0; v < vertex_count; ++v) {
    const Vec3& p = mesh.positions[v];
    const float xyz[3] = {static_cast<float>(p.x), static_cast<float>(p.y),
                          static_cast<float>(p.z)};
    attribute->SetAttributeValue(draco::AttributeValueIndex(v), xyz);
  }
  dm.SetNumFaces(mesh.triangles.size());
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    for (uint32_t i : t) {
      if (i >= vertex_count) {
        return Status(StatusCode::kInvalidMesh,
                      "Draco: triangle " + std::to_string(f) + " has a vertex index out of range");
      }
    }
    dm.SetFace(draco::FaceIndex(static_cast<uint32_t>(f)),
               {draco::PointIndex(t[0]), draco::PointIndex(t[1]), draco::PointIndex(t[2])});
  }
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, settings.quantization_bits);
  encoder.SetSpeedOptions(settings.speed, settings.speed);
  if (settings.method) {
    encoder.SetEncodingMethod(*settings.method == DracoMethod::kEdgebreaker
                                  ? draco::MESH_EDGEBREAKER_ENCODING
                                  : draco::MESH_SEQUENTIAL_ENCODING);
  }
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeMeshToBuffer(dm, &buffer);
  if (!status.ok()) {
    return Status(StatusCode::kInvalidMesh,
                  std::string("Draco refused the mesh: ") + status.error_msg());
  }
  return std::vector<uint8_t>(buffer.data(), buffer.data() + buffer.size());
}

}  // namespace semiwave::stream
