// Bit-plane coding of one refinement unit of format 2.0 (spec/FORMAT-2.md section 5): plane k
// of the three coefficient components of the new vertices of one level in one region. The
// state a[c][o] is what the planes above k told about q[c][o]: its sign and the magnitude
// bits above k (0 while the coefficient is insignificant). Per coefficient, vertex by vertex
// and component by component: a significance bit while a == 0 (then a sign bit if it is 1),
// else a refinement bit; every bit goes through an adaptive BitModel chosen by its context.
// Shared by the encoder and the decoder, so both see the same contexts.
#pragma once

#include <cstddef>
#include <cstdint>

#include "format/range_coder.h"

namespace semiwave::format {

inline constexpr int kMaxPlane = 29;  // |q| < 2^30: the decoder's 2 |a| + 2^k - 1 fits int32

// [begin, end) among a level's new vertices.
struct VertexRange {
  uint32_t begin = 0, end = 0;
};

// The models of one unit's scan: fresh for every unit (a unit decodes without the models of
// another: regions in any order), except a continuation unit (spec/FORMAT-2.md 4.2), which
// starts with the models its predecessor, the same plane's previous face range, ended with.
struct PlaneContexts {
  // component * 6 + (previous vertex's component significant) * 3 + min(2, this vertex's
  // other components significant)
  BitModel significance[18];
  BitModel sign[3];
  // component * 2 + (|a| >= 2^(k+2): the coefficient had been refined before)
  BitModel refinement[6];
};

inline uint32_t plane_magnitude(int32_t v) {
  return v < 0 ? 0u - static_cast<uint32_t>(v) : static_cast<uint32_t>(v);
}

// The decoder's value of q after its planes down to k (spec/FORMAT-2.md 6), in steps: the
// received bits plus half the interval they leave, 0 while no bit of |q| was received.
inline double plane_reconstruction(int32_t q, int k) {
  const auto m = static_cast<int32_t>(plane_magnitude(q) & ~((1u << k) - 1u));
  if (m == 0) return 0.0;
  const double r = m + 0.5 * ((1u << k) - 1u);
  return q < 0 ? -r : r;
}

// The plane's scan (spec/FORMAT-2.md 5.2), shared by both sides and the encoder's statistics:
// `bit(model, kind, c, o)` codes one bit of component c of vertex o and returns it (the
// encoder derives it from q, the decoder reads it); kind 0 significance, 1 sign, 2 refinement.
template <typename BitFn>
inline void scan_plane(PlaneContexts& m, int32_t* const a[3], const VertexRange* ranges,
                       size_t range_count, int plane, BitFn&& bit) {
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
          const int ctx = c * 2 + (plane_magnitude(v) > refined ? 1 : 0);
          if (bit(m.refinement[ctx], 2, c, o)) v += v < 0 ? -step : step;
        }
        previous[c] = v != 0;
      }
    }
  }
}

// Codes plane `plane` of q into `coder` with `models` (left as the scan ends them), updating a
// to the state after the plane.
// Preconditions: plane <= kMaxPlane; every |q| < 2^30; a holds q's bits above `plane`
// (all zero before q's first plane); ranges lie inside the arrays.
void encode_plane(RangeEncoder& coder, PlaneContexts& models, const int32_t* const q[3],
                  int32_t* const a[3], const VertexRange* ranges, size_t range_count, int plane);
// The decoder's side: reads plane `plane` into a. Any bytes decode (bounded work: one bit
// per coefficient of the ranges, plus a sign bit per new significant one).
void decode_plane(RangeDecoder& coder, PlaneContexts& models, int32_t* const a[3],
                  const VertexRange* ranges, size_t range_count, int plane);

}  // namespace semiwave::format
