// How a LEVL part's quantized wavelet coefficients become the bytes zstd compresses (the
// "part content", spec/FORMAT.md section 5). A part of n vertices has three coefficient
// arrays c[0] = normal, c[1] = tangent, c[2] = bitangent ("planes").
//
// Coding 0 (section 5.2): the planar layout alone: for k in 0..2, for i in 0..n-1:
//   varint(zigzag(c[k][i])).
// Coding 1 (section 5.3): one layout byte, then either the planar layout (layout 0) or the
// zero-run layout (layout 1): RUNS, for each plane, the zero-run lengths before each nonzero
// and the trailing zero count (m + 1 varints for m nonzeros), all planes' runs first; then
// VALUES, varint(zigzag(v) - 1) of every nonzero v in plane order.
// zigzag(x) = (x << 1) ^ (x >> 31) as uint32; varint = 7 bits per byte, low group first,
// high bit = "more bytes follow"; at most 5 bytes, canonical (no redundant zero groups).
// Every decoder here reads only data[0, size), allocates nothing and accepts exactly the
// bytes its packer produces (an accepted content re-packs to the same bytes).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace semiwave::format {

inline constexpr size_t kMaxVarintBytes = 5;

// Layout byte of a coding-1 part content (frozen).
inline constexpr uint8_t kLayoutPlanar = 0;
inline constexpr uint8_t kLayoutZeroRuns = 1;

inline uint32_t zigzag_encode(int32_t v) {
  return (static_cast<uint32_t>(v) << 1) ^ static_cast<uint32_t>(-(static_cast<int64_t>(v) < 0));
}
inline int32_t zigzag_decode(uint32_t u) {
  return static_cast<int32_t>((u >> 1) ^ (0u - (u & 1u)));
}

// Planar layout (coding 0, and coding 1's layout 0 after its layout byte).
// Appends the layout of `vertex_count` vertices (components[k][0, vertex_count)) to `out`.
void pack_coefficients(const int32_t* const components[3], size_t vertex_count,
                       std::vector<uint8_t>* out);

// Largest possible planar size for `vertex_count` vertices.
inline size_t max_packed_size(size_t vertex_count) { return vertex_count * 3 * kMaxVarintBytes; }

// Decodes exactly 3 * `vertex_count` coefficients from data[0, size) into components[k][i];
// false if the bytes end early, hold more than that, or contain a non-canonical or
// oversized varint.
bool unpack_coefficients(const uint8_t* data, size_t size, size_t vertex_count,
                         int32_t* const components[3]);

// Zero-run layout (coding 1's layout 1, without its layout byte). Appends to `out`.
void pack_zero_runs(const int32_t* const components[3], size_t vertex_count,
                    std::vector<uint8_t>* out);

// Decodes data[0, size) into components[k][0, vertex_count); false (with the reason in
// *why if given) if a run overflows its plane, the bytes end early or hold more, a varint is
// non-canonical or over 32 bits, or a value is outside int32 (varint 0xFFFFFFFF).
bool unpack_zero_runs(const uint8_t* data, size_t size, size_t vertex_count,
                      int32_t* const components[3], std::string* why = nullptr);

// Part contents of a coefficient coding (0 or 1, the HEAD values of format/chunks.h).
// Bounds on the content size S of a part of `vertex_count` >= 1 vertices, for checking a
// zstd frame's declared size before allocating: coding 0: 3n <= S <= 15n; coding 1:
// 4 <= S <= 18n + 4 (spec/FORMAT.md 5.3 derives it). {0, 0} for an unknown coding.
struct ContentSizeBounds {
  uint64_t min = 0, max = 0;
};
ContentSizeBounds part_content_size_bounds(uint8_t coding, size_t vertex_count);

// Appends the part content: for coding 0 the planar layout (`layout` must be kLayoutPlanar),
// for coding 1 the layout byte then that layout. Precondition: a known coding and layout.
void pack_part_content(uint8_t coding, uint8_t layout, const int32_t* const components[3],
                       size_t vertex_count, std::vector<uint8_t>* out);

// Decodes a whole part content of `coding`; *layout (if given) receives the layout used
// (kLayoutPlanar for coding 0). False with the reason in *why (if given) for any content
// the coding does not define, including an unknown layout byte.
bool unpack_part_content(uint8_t coding, const uint8_t* data, size_t size, size_t vertex_count,
                         int32_t* const components[3], uint8_t* layout = nullptr,
                         std::string* why = nullptr);

// "planar", "zero-runs" or "unknown".
const char* part_layout_name(uint8_t layout);

}  // namespace semiwave::format
