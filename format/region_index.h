// The region index of format 2.0 (spec/FORMAT-2.md section 4.3, ancillary chunk `rIDX`): the
// face groups of a region stream, a bounding box per group, and the size and group of every
// LAYR chunk that follows, with the levels it refines, so that a client can fetch the chunks of
// the groups it sees by byte range (and of their neighbours the coarser levels only). The parser
// checks every count against the payload before allocating.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "format/container.h"
#include "format/layered_chunks.h"

namespace semiwave::format {

struct RegionGroup {
  uint32_t first_face = 0, face_count = 0;      // base faces [first_face, first_face + count)
  std::array<float, 3> bbox_min{}, bbox_max{};  // of its faces' finest-level positions
};

struct IndexedChunk {
  uint32_t size = 0;    // the whole chunk: 12 bytes of framing + payload
  uint32_t group = 0;   // the one group whose faces its units cover
  uint32_t levels = 0;  // bit j set: some unit of it refines level j (1..J), no other bit
};

// The `levels` bit set of a chunk holding `units`.
uint32_t levels_of_units(const std::vector<LayerUnit>& units);

struct RegionIndex {
  std::vector<RegionGroup> groups;   // consecutive, covering base faces [0, F0)
  std::vector<IndexedChunk> chunks;  // the LAYR chunks after the index, in stream order
};

// Smallest LAYR chunk: framing, unit_count and one unit of four one-byte fields.
inline constexpr uint32_t kMinLayerChunkSize = kChunkOverhead + 5;

std::vector<uint8_t> serialize_region_index(const RegionIndex& index);
// kMalformed for anything but an exact, consistent payload for a base of `base_faces` faces
// and J = `levels` (group counts, face counts summing to F0, finite ordered boxes, chunk sizes
// at least kMinLayerChunkSize, groups in range, level sets non-empty within 1..J). The
// decoder's chunk-size limit applies when each chunk's framing arrives, as for any chunk.
FormatStatus parse_region_index(const uint8_t* payload, size_t length, uint32_t base_faces,
                                int levels, RegionIndex* out, std::string* why);

}  // namespace semiwave::format
