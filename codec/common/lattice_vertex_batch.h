// New vertices whose stencil is already summed, finished together (the decoder's lattice
// path): the local frame, the normal part of the prediction, the detail. Structure of arrays,
// one lane per vertex, so the compiler vectorizes the square roots and divisions across
// vertices. Every lane runs local_frame's and the synthesis's operations in their order
// (spec/FORMAT.md section 6: IEEE binary64, no contraction), so the bits are the scalar
// code's; a lane where the scalar code would branch (degenerate face normal, a normal sum
// near zero, a tangent near the 1e-12 threshold, anything non-finite) is flagged and the
// caller redoes it with finish_vertex. Standard library only (decoder side).
#pragma once

#include <cstdint>

#include "codec/common/vec3.h"

namespace semiwave {

// How the prediction becomes the new vertex's base point.
struct FinishRule {
  bool normal_part = false;  // butterfly-normal: midpoint + normal part of the offset
  bool crease = false;       // crease transforms: the midpoint on crease edges
};

struct VertexBatch {
  static constexpr int kCapacity = 64;
  int count = 0;
  // Edge x -> y, the third vertices c (left face) and d (right face), the summed stencil p,
  // the dequantized local detail; out: the finished positions where ok[i] != 0.
  alignas(64) double x[3][kCapacity];
  alignas(64) double y[3][kCapacity];
  alignas(64) double c[3][kCapacity];
  alignas(64) double d[3][kCapacity];
  alignas(64) double p[3][kCapacity];
  alignas(64) double local[3][kCapacity];
  alignas(64) double out[3][kCapacity];
  alignas(64) double ok[kCapacity];  // 1 or 0
  uint32_t index[kCapacity];  // the caller's: where lane i goes

  bool full() const { return count == kCapacity; }
  // Appends a lane; precondition: !full().
  void push(uint32_t at, const Vec3& px, const Vec3& py, const Vec3& pc, const Vec3& pd,
            const Vec3& prediction, const Vec3& detail) {
    const int i = count++;
    index[i] = at;
    put(x, i, px);
    put(y, i, py);
    put(c, i, pc);
    put(d, i, pd);
    put(p, i, prediction);
    put(local, i, detail);
  }
  static Vec3 get(const double (&a)[3][kCapacity], int i) { return {a[0][i], a[1][i], a[2][i]}; }

 private:
  static void put(double (&a)[3][kCapacity], int i, const Vec3& v) {
    a[0][i] = v.x;
    a[1][i] = v.y;
    a[2][i] = v.z;
  }
};

// Fills out and ok for lanes [0, count).
void finish_batch(const FinishRule& rule, VertexBatch* batch);

// The scalar definition one lane follows: the vertex on coarse edge x -> y with third
// vertices c and d (d null on the boundary), summed stencil p and local detail.
Vec3 finish_vertex(const FinishRule& rule, const Vec3& x, const Vec3& y, const Vec3& c,
                   const Vec3* d, const Vec3& p, const Vec3& local);

}  // namespace semiwave
