#include "format/coefficient_layout.h"

namespace semiwave::format {

void pack_coefficients(const int32_t* const components[3], size_t vertex_count,
                       std::vector<uint8_t>* out) {
  for (int k = 0; k < 3; ++k) {
    for (size_t i = 0; i < vertex_count; ++i) {
      uint32_t u = zigzag_encode(components[k][i]);
      while (u >= 0x80u) {
        out->push_back(static_cast<uint8_t>(u | 0x80u));
        u >>= 7;
      }
      out->push_back(static_cast<uint8_t>(u));
    }
  }
}

bool unpack_coefficients(const uint8_t* data, size_t size, size_t vertex_count,
                         int32_t* const components[3]) {
  size_t pos = 0;
  for (int k = 0; k < 3; ++k) {
    for (size_t i = 0; i < vertex_count; ++i) {
      uint32_t u = 0;
      for (size_t b = 0;; ++b) {
        if (pos == size || b == kMaxVarintBytes) return false;
        const uint8_t byte = data[pos++];
        if (b == kMaxVarintBytes - 1 && byte > 0x0Fu) return false;  // beyond 32 bits
        if (b > 0 && byte == 0) return false;                        // redundant zero group
        u |= static_cast<uint32_t>(byte & 0x7Fu) << (7 * b);
        if (!(byte & 0x80u)) break;
      }
      components[k][i] = zigzag_decode(u);
    }
  }
  return pos == size;
}

}  // namespace semiwave::format
