#include "codec/encoder/rd/draco_coder.h"

#include <string>

#include "codec/decoder/draco_base_mesh.h"
#include "codec/encoder/stream/draco_encode.h"

namespace semiwave::rd {

Result<std::vector<uint8_t>> draco_encode(const TriMesh& mesh, const DracoSettings& settings) {
  if (settings.compression_level < 0 || settings.compression_level > 10) {
    return Status(StatusCode::kInvalidArgument, "Draco compression level must be in 0..10, got " +
                                                    std::to_string(settings.compression_level));
  }
  stream::DracoEncodeSettings encode;
  encode.quantization_bits = settings.quantization_bits;
  encode.speed = 10 - settings.compression_level;
  encode.method = stream::DracoMethod::kEdgebreaker;
  return stream::draco_encode_mesh(mesh, encode);
}

Result<TriMesh> draco_decode(const std::vector<uint8_t>& bytes) {
  return decoder::decode_draco_base_mesh(bytes.data(), bytes.size());
}

}  // namespace semiwave::rd
