#include "format/region_index.h"

#include <cmath>

#include "format/byte_io.h"
#include "format/layered_chunks.h"

namespace semiwave::format {
namespace {

// Bytes of the shortest encoding of one group and of one chunk entry (one-byte varints).
constexpr size_t kMinGroupBytes = 1 + 24;
constexpr size_t kMinChunkBytes = 3;

FormatStatus malformed(std::string* why, const std::string& text) {
  if (why) *why = "region index: " + text;
  return FormatStatus::kMalformed;
}

}  // namespace

std::vector<uint8_t> serialize_region_index(const RegionIndex& index) {
  ByteWriter w;
  put_varint(w, static_cast<uint32_t>(index.groups.size()));
  for (const RegionGroup& g : index.groups) {
    put_varint(w, g.face_count);
    for (float v : g.bbox_min) put_f32(w, v);
    for (float v : g.bbox_max) put_f32(w, v);
  }
  put_varint(w, static_cast<uint32_t>(index.chunks.size()));
  for (const IndexedChunk& c : index.chunks) {
    put_varint(w, c.size);
    put_varint(w, c.group);
    put_varint(w, c.levels);
  }
  return std::move(w.bytes());
}

uint32_t levels_of_units(const std::vector<LayerUnit>& units) {
  uint32_t levels = 0;
  for (const LayerUnit& u : units) levels |= uint32_t{1} << (u.level & 31);
  return levels;
}

FormatStatus parse_region_index(const uint8_t* payload, size_t length, uint32_t base_faces,
                                int levels, RegionIndex* out, std::string* why) {
  ByteReader r(payload, length);
  uint32_t group_count = 0;
  if (!get_varint(r, &group_count)) return malformed(why, "group count unreadable");
  if (group_count == 0 || group_count > base_faces ||
      group_count > r.remaining() / kMinGroupBytes) {
    return malformed(why, std::to_string(group_count) + " groups for " +
                              std::to_string(base_faces) + " base faces in " +
                              std::to_string(length) + " bytes");
  }
  RegionIndex index;
  index.groups.resize(group_count);
  uint32_t next_face = 0;
  for (uint32_t i = 0; i < group_count; ++i) {
    RegionGroup& g = index.groups[i];
    if (!get_varint(r, &g.face_count)) return malformed(why, "group list cut short");
    for (float& v : g.bbox_min) get_f32(r, &v);
    bool whole = true;
    for (float& v : g.bbox_max) whole = get_f32(r, &v) && whole;
    if (!whole) return malformed(why, "group list cut short");
    if (g.face_count == 0 || g.face_count > base_faces - next_face) {
      return malformed(why, "group " + std::to_string(i) + " of " + std::to_string(g.face_count) +
                                " faces from face " + std::to_string(next_face) + " of " +
                                std::to_string(base_faces));
    }
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(g.bbox_min[k]) || !std::isfinite(g.bbox_max[k]) ||
          g.bbox_min[k] > g.bbox_max[k]) {
        return malformed(why, "group " + std::to_string(i) + ": box not finite or inverted");
      }
    }
    g.first_face = next_face;
    next_face += g.face_count;
  }
  if (next_face != base_faces) {
    return malformed(why, "groups cover " + std::to_string(next_face) + " of " +
                              std::to_string(base_faces) + " base faces");
  }
  uint32_t chunk_count = 0;
  if (!get_varint(r, &chunk_count)) return malformed(why, "chunk count unreadable");
  if (chunk_count > r.remaining() / kMinChunkBytes) {
    return malformed(why, std::to_string(chunk_count) + " chunks in " +
                              std::to_string(r.remaining()) + " bytes");
  }
  index.chunks.resize(chunk_count);
  for (uint32_t i = 0; i < chunk_count; ++i) {
    IndexedChunk& c = index.chunks[i];
    if (!get_varint(r, &c.size) || !get_varint(r, &c.group) || !get_varint(r, &c.levels)) {
      return malformed(why, "chunk list cut short");
    }
    const uint32_t any_level = levels >= 1 && levels <= 30 ? (uint32_t{2} << levels) - 2 : 0;
    if (c.levels == 0 || (c.levels & ~any_level) != 0) {
      return malformed(why, "chunk " + std::to_string(i) + " refines levels " +
                                std::to_string(c.levels) + " (a bit set within levels 1.." +
                                std::to_string(levels) + ")");
    }
    if (c.size < kMinLayerChunkSize || c.group >= group_count) {
      return malformed(why, "chunk " + std::to_string(i) + " of " + std::to_string(c.size) +
                                " bytes for group " + std::to_string(c.group) + " (" +
                                std::to_string(group_count) + " groups, chunks of at least " +
                                std::to_string(kMinLayerChunkSize) + " bytes)");
    }
  }
  if (r.remaining() != 0) {
    return malformed(why, std::to_string(r.remaining()) + " bytes after the chunk list");
  }
  *out = std::move(index);
  return FormatStatus::kOk;
}

}  // namespace semiwave::format
