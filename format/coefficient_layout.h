// How a part's quantized wavelet coefficients become bytes before zstd (coding 0,
// spec/FORMAT.md section 5.3): component-planar zigzag LEB128 varints. For a part of n
// vertices with coefficient arrays c[0] = normal, c[1] = tangent, c[2] = bitangent:
//   for k in 0..2: for i in 0..n-1: varint(zigzag(c[k][i]))
// zigzag(x) = (x << 1) ^ (x >> 31) as uint32; varint = 7 bits per byte, low group first,
// high bit = "more bytes follow"; at most 5 bytes, canonical (no redundant zero groups).
// Chosen by measurement against interleaved order, fixed-width and byte-plane layouts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace semiwave::format {

inline constexpr size_t kMaxVarintBytes = 5;

inline uint32_t zigzag_encode(int32_t v) {
  return (static_cast<uint32_t>(v) << 1) ^ static_cast<uint32_t>(-(static_cast<int64_t>(v) < 0));
}
inline int32_t zigzag_decode(uint32_t u) {
  return static_cast<int32_t>((u >> 1) ^ (0u - (u & 1u)));
}

// Appends the layout of `vertex_count` vertices (components[k][0, vertex_count)) to `out`.
void pack_coefficients(const int32_t* const components[3], size_t vertex_count,
                       std::vector<uint8_t>* out);

// Largest possible packed size for `vertex_count` vertices (bounds zstd's output buffer).
inline size_t max_packed_size(size_t vertex_count) { return vertex_count * 3 * kMaxVarintBytes; }

// Decodes exactly 3 * `vertex_count` coefficients from data[0, size) into components[k][i];
// false if the bytes end early, hold more than that, or contain a non-canonical or
// oversized varint.
bool unpack_coefficients(const uint8_t* data, size_t size, size_t vertex_count,
                         int32_t* const components[3]);

}  // namespace semiwave::format
