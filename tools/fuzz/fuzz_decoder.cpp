// libFuzzer target over the decoder's whole input surface. Input = one mode byte, then the
// stream bytes. Mode bit 7: feed in pieces of 1 + (mode & 0x3F) bytes (the incremental
// paths); bit 6: first rewrite every chunk's CRC to match, so mutations get past the
// checksum into the header, Draco, zstd and coefficient parsers. Mode 0x20 without bit 7: a
// range-fetching client, once a region index is in (fed whole, a chunk at a time, up to it):
// the indexed chunks of the odd regions, each after skip_to, then those of the even regions
// (skipping back), then the end chunk; the index's offsets, sizes, levels and boxes are read
// through the C API and checked against the stream.
// Then finish(), every ready level is read back, the finest level is predicted from them, and
// the adaptive mesh is read. Any
// crash, sanitizer report, leak or hang is a bug. Seeds: the golden streams with a few mode bytes
// (tools/fuzz.sh).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "codec/decoder/semiwave_decoder.h"
#include "format/container.h"
#include "format/crc32.h"

namespace {

void fix_checksums(std::vector<uint8_t>* s) {
  size_t pos = semiwave::format::kPreambleSize;
  while (pos + semiwave::format::kChunkOverhead <= s->size()) {
    const uint32_t length = semiwave::format::load_u32(s->data() + pos + 4);
    if (length > s->size() - pos - semiwave::format::kChunkOverhead) break;
    const uint32_t crc = semiwave::format::crc32(s->data() + pos, 8 + size_t{length});
    for (int i = 0; i < 4; ++i) (*s)[pos + 8 + length + i] = static_cast<uint8_t>(crc >> (8 * i));
    pos += semiwave::format::kChunkOverhead + length;
  }
}

// The region client of mode 0x20. Chunks up to the index are fed whole, by their framing.
void feed_regions(swv_decoder* d, const std::vector<uint8_t>& s) {
  const size_t preamble = semiwave::format::kPreambleSize;
  if (swv_decoder_feed(d, s.data(), s.size() < preamble ? s.size() : preamble) != SWV_OK) return;
  size_t pos = preamble;
  swv_region_index_info info;
  while (swv_decoder_region_index(d, &info) != SWV_OK) {
    if (pos + semiwave::format::kChunkOverhead > s.size()) return;
    const uint64_t end = pos + uint64_t{semiwave::format::kChunkOverhead} +
                         semiwave::format::load_u32(s.data() + pos + 4);
    if (end > s.size() || swv_decoder_feed(d, s.data() + pos, end - pos) != SWV_OK) return;
    pos = end;
  }
  if (info.layers_offset != pos || info.end_offset < pos) __builtin_trap();
  uint64_t next = info.layers_offset;
  for (uint32_t i = 0; i < info.chunk_count; ++i) {
    swv_indexed_chunk c;
    if (swv_decoder_indexed_chunk(d, i, &c) != SWV_OK || c.offset != next) __builtin_trap();
    if (c.levels == 0) __builtin_trap();  // the index promises a non-empty level set
    next += c.size;
    swv_region_info r;
    if (swv_decoder_region(d, c.region, &r) != SWV_OK) __builtin_trap();
  }
  if (next != info.end_offset) __builtin_trap();
  // The odd regions, then the even ones (skipping back): any order of regions is allowed.
  for (uint32_t parity : {1u, 0u}) {
    for (uint32_t i = 0; i < info.chunk_count; ++i) {
      swv_indexed_chunk c;
      if (swv_decoder_indexed_chunk(d, i, &c) != SWV_OK) __builtin_trap();
      if (c.region % 2 != parity || c.offset + c.size > s.size()) continue;
      if (swv_decoder_skip_to(d, c.offset) != SWV_OK) return;
      if (swv_decoder_feed(d, s.data() + c.offset, c.size) != SWV_OK) return;
    }
  }
  if (info.end_offset >= s.size() || swv_decoder_skip_to(d, info.end_offset) != SWV_OK) return;
  swv_decoder_feed(d, s.data() + info.end_offset, s.size() - info.end_offset);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const uint8_t mode = data[0];
  std::vector<uint8_t> stream(data + 1, data + size);
  if (mode & 0x40u) fix_checksums(&stream);
  swv_limits limits;
  swv_limits_default(&limits);
  limits.max_faces = 1u << 20;  // keep each input's work small
  limits.max_vertices = 1u << 19;
  limits.max_chunk_bytes = 1u << 22;
  swv_decoder* d = swv_decoder_create(&limits);
  if (d == nullptr) return 0;
  const size_t piece = (mode & 0x80u) ? 1 + (mode & 0x3Fu) : stream.size() + 1;
  if ((mode & 0xA0u) == 0x20u) {
    feed_regions(d, stream);
  } else {
    for (size_t i = 0; i < stream.size(); i += piece) {
      const size_t n = piece < stream.size() - i ? piece : stream.size() - i;
      if (swv_decoder_feed(d, stream.data() + i, n) != SWV_OK) break;
    }
  }
  swv_decoder_finish(d);
  (void)swv_decoder_error_message(d);
  const int ready = swv_decoder_levels_ready(d);
  for (int k = 0; k < ready; ++k) {
    size_t v = 0, t = 0;
    if (swv_decoder_mesh(d, k, nullptr, 0, nullptr, 0, &v, &t) != SWV_OK) __builtin_trap();
    std::vector<float> xyz(3 * v);
    std::vector<uint32_t> idx(3 * t);
    if (swv_decoder_mesh(d, k, xyz.data(), v, idx.data(), idx.size(), nullptr, nullptr) != SWV_OK)
      __builtin_trap();
    for (uint32_t i : idx) {
      if (i >= v) __builtin_trap();  // the decoder promises valid indices
    }
  }
  // The finest level predicted from the ready ones (missing coefficients taken as zero).
  const int levels = swv_decoder_level_count(d);
  if (ready > 0 && levels > 0) {
    size_t v = 0, t = 0;
    if (swv_decoder_predicted_mesh(d, levels - 1, nullptr, 0, nullptr, 0, &v, &t) != SWV_OK)
      __builtin_trap();
    std::vector<double> xyz(3 * v);
    std::vector<uint32_t> idx(3 * t);
    const swv_status s = swv_decoder_predicted_mesh_double(d, levels - 1, xyz.data(), v, idx.data(),
                                                           idx.size(), nullptr, nullptr);
    if (s != SWV_OK && s != SWV_ERROR_OUT_OF_MEMORY) __builtin_trap();
    for (uint32_t i : idx) {
      if (s == SWV_OK && i >= v) __builtin_trap();
    }
  }
  // The adaptive mesh: valid indices whatever the faces' levels.
  if (ready > 0) {
    size_t v = 0, t = 0;
    if (swv_decoder_adaptive_mesh(d, nullptr, 0, nullptr, 0, &v, &t) != SWV_OK) __builtin_trap();
    std::vector<float> xyz(3 * v);
    std::vector<uint32_t> idx(3 * t);
    const swv_status s =
        swv_decoder_adaptive_mesh(d, xyz.data(), v, idx.data(), idx.size(), nullptr, nullptr);
    if (s != SWV_OK && s != SWV_ERROR_OUT_OF_MEMORY) __builtin_trap();
    for (uint32_t i : idx) {
      if (s == SWV_OK && i >= v) __builtin_trap();
    }
  }
  swv_decoder_destroy(d);
  return 0;
}
