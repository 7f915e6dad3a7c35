// Level 0 of a stream: the base mesh from the BASE chunk's Draco bitstream.
// Vertex i of the result is Draco's PointIndex i (position: the POSITION attribute's
// mapped value, float32 widened to double); triangle f is Draco's FaceIndex f with its
// corners in Draco's order. Encoder and decoder both use exactly this mapping.
#pragma once

#include <cstddef>
#include <cstdint>

#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"

namespace semiwave::decoder {

// Decodes `size` bytes (already length- and CRC-checked by the caller). Fails
// (kMalformedInput) when Draco refuses the bytes, the geometry is not a triangle mesh with
// 3-component positions, a position is not finite, or a face index is out of range.
Result<TriMesh> decode_draco_base_mesh(const uint8_t* data, size_t size);

}  // namespace semiwave::decoder
