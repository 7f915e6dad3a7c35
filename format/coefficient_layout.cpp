#include "format/coefficient_layout.h"

#include "format/chunks.h"

namespace semiwave::format {
namespace {

void put_varint(uint32_t u, std::vector<uint8_t>* out) {
  while (u >= 0x80u) {
    out->push_back(static_cast<uint8_t>(u | 0x80u));
    u >>= 7;
  }
  out->push_back(static_cast<uint8_t>(u));
}

// Reads one canonical varint of at most 32 bits at data[*pos, size); false if it is cut off,
// has a redundant zero group, or does not fit in 32 bits.
bool get_varint(const uint8_t* data, size_t size, size_t* pos, uint32_t* out) {
  if (*pos < size && data[*pos] < 0x80u) {  // one byte: most runs and values
    *out = data[(*pos)++];
    return true;
  }
  uint32_t u = 0;
  for (size_t b = 0;; ++b) {
    if (*pos == size || b == kMaxVarintBytes) return false;
    const uint8_t byte = data[(*pos)++];
    if (b == kMaxVarintBytes - 1 && byte > 0x0Fu) return false;  // beyond 32 bits
    if (b > 0 && byte == 0) return false;                        // redundant zero group
    u |= static_cast<uint32_t>(byte & 0x7Fu) << (7 * b);
    if (!(byte & 0x80u)) break;
  }
  *out = u;
  return true;
}

bool fail(std::string* why, const char* text) {
  if (why) *why = text;
  return false;
}

}  // namespace

void pack_coefficients(const int32_t* const components[3], size_t vertex_count,
                       std::vector<uint8_t>* out) {
  for (int k = 0; k < 3; ++k) {
    for (size_t i = 0; i < vertex_count; ++i) put_varint(zigzag_encode(components[k][i]), out);
  }
}

bool unpack_coefficients(const uint8_t* data, size_t size, size_t vertex_count,
                         int32_t* const components[3]) {
  size_t pos = 0;
  for (int k = 0; k < 3; ++k) {
    for (size_t i = 0; i < vertex_count; ++i) {
      uint32_t u = 0;
      if (!get_varint(data, size, &pos, &u)) return false;
      components[k][i] = zigzag_decode(u);
    }
  }
  return pos == size;
}

void pack_zero_runs(const int32_t* const components[3], size_t vertex_count,
                    std::vector<uint8_t>* out) {
  for (int k = 0; k < 3; ++k) {
    uint32_t run = 0;
    for (size_t i = 0; i < vertex_count; ++i) {
      if (components[k][i] == 0) {
        ++run;
      } else {
        put_varint(run, out);
        run = 0;
      }
    }
    put_varint(run, out);  // trailing zeros, possibly none
  }
  for (int k = 0; k < 3; ++k) {
    for (size_t i = 0; i < vertex_count; ++i) {
      if (components[k][i] != 0) put_varint(zigzag_encode(components[k][i]) - 1u, out);
    }
  }
}

bool unpack_zero_runs(const uint8_t* data, size_t size, size_t vertex_count,
                      int32_t* const components[3], std::string* why) {
  size_t pos = 0;
  // RUNS: the zeros written, each plane's runs checked and where they start remembered.
  size_t runs_at[3];
  for (int k = 0; k < 3; ++k) {
    runs_at[k] = pos;
    size_t filled = 0;
    for (;;) {
      uint32_t run = 0;
      if (!get_varint(data, size, &pos, &run)) {
        return fail(why, "zero run cut off, non-canonical or over 32 bits");
      }
      if (run > vertex_count - filled) return fail(why, "zero run overflows its plane");
      for (size_t i = 0; i < run; ++i) components[k][filled + i] = 0;
      filled += run;
      if (filled == vertex_count) break;
      ++filled;  // a nonzero value's place
    }
  }
  // VALUES, in the same order: the runs read again say where each goes (no scan of the
  // planes for their nonzero places).
  for (int k = 0; k < 3; ++k) {
    size_t at = runs_at[k], filled = 0;
    for (;;) {
      uint32_t run = 0;
      get_varint(data, size, &at, &run);  // checked above
      filled += run;
      if (filled == vertex_count) break;
      uint32_t u = 0;
      if (!get_varint(data, size, &pos, &u)) {
        return fail(why, "nonzero value missing, non-canonical or over 32 bits");
      }
      if (u == 0xFFFFFFFFu) return fail(why, "nonzero value outside int32");
      components[k][filled++] = zigzag_decode(u + 1u);
    }
  }
  if (pos != size) return fail(why, "bytes after the last nonzero value");
  return true;
}

ContentSizeBounds part_content_size_bounds(uint8_t coding, size_t vertex_count) {
  const uint64_t n = vertex_count;
  switch (coding) {
    case kCodingZigzagVarintPlanarZstd:
      return {3 * n, 3 * kMaxVarintBytes * n};
    case kCodingPerPartLayout:
      // Layout 0: 1 + [3n, 15n]. Layout 1: each plane has m + 1 runs of total n - m, a run
      // r costing max(1, r) bytes at most, so <= n + 1 bytes of runs and 5m of values: at
      // most 6n + 1 per plane; at least one byte per plane.
      return {4, 18 * n + 4};
    default:
      return {0, 0};
  }
}

void pack_part_content(uint8_t coding, uint8_t layout, const int32_t* const components[3],
                       size_t vertex_count, std::vector<uint8_t>* out) {
  if (coding == kCodingPerPartLayout) out->push_back(layout);
  if (layout == kLayoutZeroRuns) {
    pack_zero_runs(components, vertex_count, out);
  } else {
    pack_coefficients(components, vertex_count, out);
  }
}

bool unpack_part_content(uint8_t coding, const uint8_t* data, size_t size, size_t vertex_count,
                         int32_t* const components[3], uint8_t* layout, std::string* why) {
  if (layout) *layout = kLayoutPlanar;
  if (coding == kCodingZigzagVarintPlanarZstd) {
    return unpack_coefficients(data, size, vertex_count, components) ||
           fail(why, "coefficient varints invalid or of wrong count");
  }
  if (coding != kCodingPerPartLayout) return fail(why, "unknown coefficient coding");
  if (size == 0) return fail(why, "part content without its layout byte");
  if (layout) *layout = data[0];
  switch (data[0]) {
    case kLayoutPlanar:
      return unpack_coefficients(data + 1, size - 1, vertex_count, components) ||
             fail(why, "planar layout: coefficient varints invalid or of wrong count");
    case kLayoutZeroRuns:
      return unpack_zero_runs(data + 1, size - 1, vertex_count, components, why);
    default:
      if (why) *why = "unknown part layout " + std::to_string(data[0]);
      return false;
  }
}

const char* part_layout_name(uint8_t layout) {
  switch (layout) {
    case kLayoutPlanar:
      return "planar";
    case kLayoutZeroRuns:
      return "zero-runs";
    default:
      return "unknown";
  }
}

}  // namespace semiwave::format
