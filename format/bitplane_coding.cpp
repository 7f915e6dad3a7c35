#include "format/bitplane_coding.h"

namespace semiwave::format {
namespace {

uint32_t magnitude(int32_t v) { return v < 0 ? 0u - static_cast<uint32_t>(v) : uint32_t(v); }

// The plane's scan, shared by both sides: `bit(model, kind, value)` codes one bit (the
// encoder derives it from q, the decoder reads it); kind 0 significance, 1 sign, 2 refinement.
template <typename BitFn>
void scan_plane(int32_t* const a[3], const VertexRange* ranges, size_t range_count, int plane,
                BitFn&& bit) {
  PlaneContexts m;
  const auto step = static_cast<int32_t>(1u << plane);
  const uint32_t refined = 2u << plane;  // |a| above this: refined before
  for (size_t r = 0; r < range_count; ++r) {
    bool previous[3] = {false, false, false};
    for (uint32_t o = ranges[r].begin; o < ranges[r].end; ++o) {
      for (int c = 0; c < 3; ++c) {
        int32_t& v = a[c][o];
        if (v == 0) {
          int others = 0;
          for (int d = 0; d < 3; ++d) others += d != c && a[d][o] != 0;
          const int ctx = c * 6 + (previous[c] ? 3 : 0) + (others < 2 ? others : 2);
          if (bit(m.significance[ctx], 0, c, o)) v = bit(m.sign[c], 1, c, o) ? -step : step;
        } else {
          const int ctx = c * 2 + (magnitude(v) > refined ? 1 : 0);
          if (bit(m.refinement[ctx], 2, c, o)) v += v < 0 ? -step : step;
        }
        previous[c] = v != 0;
      }
    }
  }
}

}  // namespace

void encode_plane(RangeEncoder& coder, const int32_t* const q[3], int32_t* const a[3],
                  const VertexRange* ranges, size_t range_count, int plane) {
  scan_plane(a, ranges, range_count, plane, [&](BitModel& model, int kind, int c, uint32_t o) {
    const int32_t v = q[c][o];
    const int b = kind == 1 ? (v < 0 ? 1 : 0) : static_cast<int>((magnitude(v) >> plane) & 1u);
    coder.encode(model, b);
    return b;
  });
}

void decode_plane(RangeDecoder& coder, int32_t* const a[3], const VertexRange* ranges,
                  size_t range_count, int plane) {
  scan_plane(a, ranges, range_count, plane,
             [&](BitModel& model, int, int, uint32_t) { return coder.decode(model); });
}

}  // namespace semiwave::format
