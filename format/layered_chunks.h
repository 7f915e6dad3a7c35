// Payloads of the critical chunks of format 2.0 (spec/FORMAT-2.md section 4): the compact
// stream header (HEAD), and the header of a layer chunk (LAYR).
// Parsers check every field, reserved bits included, and report the first problem in `why`.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "format/byte_io.h"
#include "format/container.h"

namespace semiwave::format {

// LEB128, canonical (spec/FORMAT.md 5.1's varint), at most 5 bytes, value < 2^32; get_varint
// fails on a short, over-long or too large encoding.
void put_varint(ByteWriter& w, uint32_t v);
bool get_varint(ByteReader& r, uint32_t* v);
// IEEE-754 binary32, little-endian bits.
void put_f32(ByteWriter& w, float v);
bool get_f32(ByteReader& r, float* v);

struct LayeredHeader {
  uint8_t transform = 3;  // format/chunks.h's values (butterfly-normal by default)
  uint8_t levels = 0;     // J
  uint8_t update = 0;
  uint32_t base_vertex_count = 0;
  uint32_t base_face_count = 0;
  // Finest quantization steps (normal, tangential), the same at every level: a coefficient
  // with all its planes is q * step.
  double step_normal = 0, step_tangent = 0;
  std::array<float, 3> bbox_min{}, bbox_max{};  // informative
  // > 0: level-0 units refine the base vertices' coordinates in steps of this (spec 3.3);
  // 0: the base is BASE's decoded mesh and a level-0 unit is malformed.
  double step_base = 0;
};

inline constexpr size_t kLayeredHeaderSize = 60;

// A base coordinate after level-0 planes (spec/FORMAT-2.md 6): BASE's decoded coordinate
// plus twice_r halves of step_base (twice_r = 2 r, exactly 2 q once plane 0 is in). Shared
// by the encoder's closed loop and the decoder, so both compute the same bits.
inline double refined_base_coordinate(double decoded, int32_t twice_r, double step_base) {
  return decoded + static_cast<double>(twice_r) * (step_base * 0.5);
}

std::vector<uint8_t> serialize_layered_header(const LayeredHeader& header);
// kUnsupportedFeature for an unknown transform or update, kMalformed otherwise.
FormatStatus parse_layered_header(const uint8_t* payload, size_t length, LayeredHeader* out,
                                  std::string* why);

// One refinement unit: bit-plane `plane` of level `level` over base faces
// [first_face, first_face + face_count) (the coefficients those faces own, section 3.2);
// level 0 (the base vertices' coordinates) always covers every base face. A continuation
// (`continues`, bit 7 of the plane byte) starts with the models the stream's previous unit
// ended with: that unit must be the same level and plane over the faces just before
// first_face (checked by the decoder, which knows the previous unit; never in a region stream).
struct LayerUnit {
  uint8_t level = 1;
  uint8_t plane = 0;
  uint32_t first_face = 0;
  uint32_t face_count = 1;
  bool continues = false;
};

inline constexpr uint8_t kUnitContinues = 0x80;  // in the plane byte
inline constexpr uint8_t kUnitPlaneMask = 0x1F;  // bits 5 and 6 are reserved (0)

// Whether `next` may continue `previous`'s models: the same level and plane, over the faces
// right after previous's.
inline bool continues_unit(const LayerUnit& previous, const LayerUnit& next) {
  return previous.level == next.level && previous.plane == next.plane &&
         uint64_t{previous.first_face} + previous.face_count == next.first_face;
}

// Writes unit_count (1..255) then the units; the range-coded bytes follow.
void write_layer_chunk_header(ByteWriter& out, const std::vector<LayerUnit>& units);
// Parses the units (checked against J, F0 and the plane limit; level 0 only with
// base_units, the header's step_base > 0, and over all F0 faces); *header_size receives the
// offset of the range-coded bytes.
FormatStatus parse_layer_chunk_header(const uint8_t* payload, size_t length, int levels,
                                      uint32_t base_faces, std::vector<LayerUnit>* units,
                                      size_t* header_size, std::string* why,
                                      bool base_units = false);

}  // namespace semiwave::format
