// TriMesh -> Draco bitstream, positions and triangles only: the one place the encoder side
// builds a draco::Mesh (the base mesh coder and the rate-distortion baselines both use it).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"

namespace semiwave::stream {

enum class DracoMethod { kEdgebreaker, kSequential };

struct DracoEncodeSettings {
  int quantization_bits = 14;         // positions, 1..30 (Draco quantizes on the bounding box)
  int speed = 0;                      // Draco encoder speed 0..10 (decoder speed is set equal)
  std::optional<DracoMethod> method;  // unset: Draco's own choice for the speed
};

// Positions are stored as float32 (Draco's input), then quantized. Fails with
// kInvalidArgument for settings out of range, kInvalidMesh for an empty mesh, an index out of
// range, or a mesh Draco refuses (with Draco's message).
Result<std::vector<uint8_t>> draco_encode_mesh(const TriMesh& mesh,
                                               const DracoEncodeSettings& settings);

}  // namespace semiwave::stream
