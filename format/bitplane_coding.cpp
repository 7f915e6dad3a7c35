#include "format/bitplane_coding.h"

namespace semiwave::format {

void encode_plane(RangeEncoder& coder, PlaneContexts& models, const int32_t* const q[3],
                  int32_t* const a[3], const VertexRange* ranges, size_t range_count, int plane) {
  scan_plane(
      models, a, ranges, range_count, plane, [&](BitModel& model, int kind, int c, uint32_t o) {
        const int32_t v = q[c][o];
        const int b =
            kind == 1 ? (v < 0 ? 1 : 0) : static_cast<int>((plane_magnitude(v) >> plane) & 1u);
        coder.encode(model, b);
        return b;
      });
}

void decode_plane(RangeDecoder& coder, PlaneContexts& models, int32_t* const a[3],
                  const VertexRange* ranges, size_t range_count, int plane) {
  scan_plane(models, a, ranges, range_count, plane,
             [&](BitModel& model, int, int, uint32_t) { return coder.decode(model); });
}

}  // namespace semiwave::format
