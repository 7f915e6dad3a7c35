// Draco as a single-rate positions-only mesh coder: the baseline a user would pick first.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"

namespace semiwave::rd {

struct DracoSettings {
  int quantization_bits = 11;  // positions, 1..30 (Draco quantizes on the bounding box)
  int compression_level = 10;  // 0..10, Draco's command-line convention: speed = 10 - level
};

// Encodes positions and triangles only (no normals, no attributes), Edgebreaker.
// kInvalidArgument for settings out of range, kInvalidMesh for an empty mesh or one Draco
// refuses, with Draco's message.
Result<std::vector<uint8_t>> draco_encode(const TriMesh& mesh, const DracoSettings& settings);

// Decodes what draco_encode wrote (any Draco triangle mesh with positions): Draco's vertex
// and face order, float32 positions. kMalformedInput when Draco cannot decode the bytes.
Result<TriMesh> draco_decode(const std::vector<uint8_t>& bytes);

}  // namespace semiwave::rd
