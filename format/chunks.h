// Payloads of the critical chunks of format 1.0 (spec/FORMAT.md section 4): the stream
// header (HEAD) and the per-level coefficient chunk header (LEVL). Parsers check every
// field, reserved bits included, and report the first problem in `why`.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "format/byte_io.h"
#include "format/container.h"

namespace semiwave::format {

inline constexpr int kMaxLevels = 12;  // 4^12 * F0 faces is far past any sane limit

// On-disk values of the wavelet transform (frozen; same numbers as WaveletTransform).
inline constexpr uint8_t kTransformLinear = 0;
inline constexpr uint8_t kTransformLoop = 1;
inline constexpr uint8_t kTransformButterfly = 2;
inline constexpr uint8_t kTransformButterflyNormal = 3;        // takes no update step
inline constexpr uint8_t kTransformLoopCrease = 4;             // takes no update step
inline constexpr uint8_t kTransformButterflyNormalCrease = 5;  // takes no update step
// On-disk values of the coefficient coding (frozen; format/coefficient_layout.h).
inline constexpr uint8_t kCodingZigzagVarintPlanarZstd = 0;  // planar varints in every part
inline constexpr uint8_t kCodingPerPartLayout = 1;  // a layout byte per part: planar or zero runs
// On-disk values of the lifting update step (frozen; same numbers as WaveletUpdate).
inline constexpr uint8_t kUpdateNone = 0;
inline constexpr uint8_t kUpdateEdgeEighth = 1;
inline constexpr uint8_t kUpdateLoopVertex = 2;  // Loop's vertex rule: transform Loop only

struct StreamHeader {
  uint32_t flags = 0;  // reserved, must be 0 in 1.x
  uint8_t transform = kTransformLoop;
  uint8_t levels = 0;  // J: number of refinement levels after the base mesh
  uint8_t coefficient_coding = kCodingZigzagVarintPlanarZstd;
  uint8_t update = kUpdateNone;
  uint32_t base_vertex_count = 0;
  uint32_t base_face_count = 0;
  std::array<double, 3> bbox_min{}, bbox_max{};  // of the encoder's input mesh
  // Quantization steps (normal, tangential) of levels 1..J: a detail is q * step.
  std::vector<std::array<double, 2>> steps;
};

inline constexpr size_t kHeaderFixedSize = 64;
inline constexpr size_t kHeaderStepBytesPerLevel = 16;

std::vector<uint8_t> serialize_header(const StreamHeader& header);
FormatStatus parse_header(const uint8_t* payload, size_t length, StreamHeader* out,
                          std::string* why);

// Faces of level `level` for a base of `base_faces` faces: F0 * 4^level (no overflow for
// level <= kMaxLevels).
inline uint64_t level_face_count(uint32_t base_faces, int level) {
  return static_cast<uint64_t>(base_faces) << (2 * level);
}

// Split kinds of a LEVL chunk (frozen). 1.0 defines only contiguous vertex ranges.
inline constexpr uint8_t kSplitVertexRange = 0;

struct LevelChunkHeader {
  uint8_t level = 0;  // 1..J
  uint8_t split_kind = kSplitVertexRange;
  uint16_t part = 0;          // 0..part_count-1, in stream order
  uint16_t part_count = 1;    // >= 1
  uint32_t first_vertex = 0;  // among the level's new vertices
  uint32_t vertex_count = 0;  // new vertices covered by this part
};

inline constexpr size_t kLevelChunkHeaderSize = 16;

void write_level_chunk_header(ByteWriter& out, const LevelChunkHeader& h);
// Parses the first kLevelChunkHeaderSize bytes; the zstd frame follows them.
FormatStatus parse_level_chunk_header(const uint8_t* payload, size_t length, LevelChunkHeader* out,
                                      std::string* why);

}  // namespace semiwave::format
