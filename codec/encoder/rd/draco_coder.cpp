#include "codec/encoder/rd/draco_coder.h"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

#include <string>

namespace semiwave::rd {

Result<std::vector<uint8_t>> draco_encode(const TriMesh& mesh, const DracoSettings& settings) {
  if (settings.quantization_bits < 1 || settings.quantization_bits > 30) {
    return Status(StatusCode::kInvalidArgument, "Draco quantization bits must be in 1..30, got " +
                                                    std::to_string(settings.quantization_bits));
  }
  if (settings.compression_level < 0 || settings.compression_level > 10) {
    return Status(StatusCode::kInvalidArgument, "Draco compression level must be in 0..10, got " +
                                                    std::to_string(settings.compression_level));
  }
  if (mesh.triangles.empty() || mesh.positions.empty()) {
    return Status(StatusCode::kInvalidMesh, "Draco: empty mesh");
  }
  const auto vertex_count = static_cast<uint32_t>(mesh.positions.size());
  draco::Mesh dm;
  dm.set_num_points(vertex_count);
  draco::GeometryAttribute position;
  position.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32, false,
                sizeof(float) * 3, 0);
  const int attribute_id = dm.AddAttribute(position, /*identity_mapping=*/true, vertex_count);
  draco::PointAttribute* attribute = dm.attribute(attribute_id);
  for (uint32_t v = 0; v < vertex_count; ++v) {
    const Vec3& p = mesh.positions[v];
    const float xyz[3] = {static_cast<float>(p.x), static_cast<float>(p.y),
                          static_cast<float>(p.z)};
    attribute->SetAttributeValue(draco::AttributeValueIndex(v), xyz);
  }
  dm.SetNumFaces(mesh.triangles.size());
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    if (t[0] >= vertex_count || t[1] >= vertex_count || t[2] >= vertex_count) {
      return Status(StatusCode::kInvalidMesh,
                    "Draco: triangle " + std::to_string(f) + " has a vertex index out of range");
    }
    dm.SetFace(draco::FaceIndex(static_cast<uint32_t>(f)),
               {draco::PointIndex(t[0]), draco::PointIndex(t[1]), draco::PointIndex(t[2])});
  }
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, settings.quantization_bits);
  const int speed = 10 - settings.compression_level;
  encoder.SetSpeedOptions(speed, speed);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeMeshToBuffer(dm, &buffer);
  if (!status.ok()) {
    return Status(StatusCode::kInvalidMesh,
                  std::string("Draco refused the mesh: ") + status.error_msg());
  }
  return std::vector<uint8_t>(buffer.data(), buffer.data() + buffer.size());
}

Result<TriMesh> draco_decode(const std::vector<uint8_t>& bytes) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) {
    return Status(StatusCode::kMalformedInput,
                  std::string("Draco could not decode the mesh: ") + decoded.status().error_msg());
  }
  const std::unique_ptr<draco::Mesh> dm = std::move(decoded).value();
  const draco::PointAttribute* position = dm->GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (position == nullptr || position->num_components() != 3) {
    return Status(StatusCode::kMalformedInput, "Draco mesh has no 3D positions");
  }
  TriMesh mesh;
  mesh.positions.resize(dm->num_points());
  for (draco::PointIndex p(0); p < dm->num_points(); ++p) {
    float xyz[3];
    position->GetMappedValue(p, xyz);
    mesh.positions[p.value()] = {xyz[0], xyz[1], xyz[2]};
  }
  mesh.triangles.resize(dm->num_faces());
  for (draco::FaceIndex f(0); f < dm->num_faces(); ++f) {
    const draco::Mesh::Face& face = dm->face(f);
    mesh.triangles[f.value()] = {face[0].value(), face[1].value(), face[2].value()};
  }
  return mesh;
}

}  // namespace semiwave::rd
