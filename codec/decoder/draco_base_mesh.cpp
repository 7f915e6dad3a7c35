#include "codec/decoder/draco_base_mesh.h"

#include <draco/compression/decode.h>
#include <draco/mesh/mesh.h>

#include <cmath>
#include <memory>
#include <string>

namespace semiwave::decoder {

Result<TriMesh> decode_draco_base_mesh(const uint8_t* data, size_t size) {
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(data), size);
  const auto type = draco::Decoder::GetEncodedGeometryType(&buffer);
  if (!type.ok() || type.value() != draco::TRIANGULAR_MESH) {
    return Status(StatusCode::kMalformedInput, "Draco bitstream is not a triangle mesh");
  }
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok()) {
    return Status(
        StatusCode::kMalformedInput,
        std::string("Draco could not decode the base mesh: ") + decoded.status().error_msg());
  }
  const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
  const draco::PointAttribute* position =
      mesh->GetNamedAttribute(draco::GeometryAttribute::POSITION);
  if (position == nullptr || position->num_components() != 3) {
    return Status(StatusCode::kMalformedInput, "Draco base mesh has no 3D positions");
  }
  TriMesh out;
  const uint32_t points = mesh->num_points();
  out.positions.resize(points);
  for (draco::PointIndex p(0); p < points; ++p) {
    float xyz[3];
    const draco::AttributeValueIndex value = position->mapped_index(p);
    if (value.value() >= position->size() || !position->ConvertValue<float, 3>(value, xyz)) {
      return Status(StatusCode::kMalformedInput, "Draco base mesh positions are unreadable");
    }
    const Vec3 v{xyz[0], xyz[1], xyz[2]};
    if (!is_finite(v)) {
      return Status(StatusCode::kMalformedInput, "Draco base mesh has a non-finite position");
    }
    out.positions[p.value()] = v;
  }
  out.triangles.resize(mesh->num_faces());
  for (draco::FaceIndex f(0); f < mesh->num_faces(); ++f) {
    const draco::Mesh::Face& face = mesh->face(f);
    for (int k = 0; k < 3; ++k) {
      if (face[k].value() >= points) {
        return Status(StatusCode::kMalformedInput, "Draco base mesh face index out of range");
      }
      out.triangles[f.value()][k] = face[k].value();
    }
  }
  return out;
}

}  // namespace semiwave::decoder
