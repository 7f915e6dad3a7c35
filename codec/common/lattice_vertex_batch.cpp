#include "codec/common/lattice_vertex_batch.h"

#include <cfloat>
#include <cmath>
#include <cstring>

#include "codec/common/local_frame.h"

// x86-64 GCC: an AVX2 clone of the lane loop, picked at load time, next to the SSE2
// baseline (the same operations, 4 lanes instead of 2; the build never contracts to FMA).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__)
#define SEMIWAVE_LANE_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SEMIWAVE_LANE_CLONES
#endif

namespace semiwave {
namespace {

// Lower bound on |t|^2 / |edge|^2 above which local_frame's test
// norm(t) > 1e-12 * norm(edge) holds whatever the roundings of both square roots and the
// product (1.01 > (1 + 2^-52)^3); below it, or with |edge|^2 under kMinEdge2 (where
// 1e-12 * norm(edge) or this product could lose bits to underflow), the lane goes scalar.
constexpr double kTangentRatio2 = 1.01e-24;
constexpr double kMinEdge2 = 1e-250;

// a where `take_a`, else b, as a bitwise blend the vectorizer keeps branch-free.
inline double select(bool take_a, double a, double b) {
  uint64_t ua, ub;
  std::memcpy(&ua, &a, 8);
  std::memcpy(&ub, &b, 8);
  const uint64_t mask = 0 - static_cast<uint64_t>(take_a);
  const uint64_t r = (ua & mask) | (ub & ~mask);
  double out;
  std::memcpy(&out, &r, 8);
  return out;
}

template <bool kNormalPart, bool kCrease>
inline __attribute__((always_inline)) void finish_lanes(VertexBatch* b) {
  const int count = b->count;
  const double(&X)[3][VertexBatch::kCapacity] = b->x;
  const double(&Y)[3][VertexBatch::kCapacity] = b->y;
  const double(&C)[3][VertexBatch::kCapacity] = b->c;
  const double(&D)[3][VertexBatch::kCapacity] = b->d;
  const double(&P)[3][VertexBatch::kCapacity] = b->p;
  const double(&L)[3][VertexBatch::kCapacity] = b->local;
  double(&O)[3][VertexBatch::kCapacity] = b->out;
  for (int i = 0; i < count; ++i) {
    const double x0 = X[0][i], x1 = X[1][i], x2 = X[2][i];
    const double y0 = Y[0][i], y1 = Y[1][i], y2 = Y[2][i];
    // edge = y - x, also the first face normal's first side.
    const double e0 = y0 - x0, e1 = y1 - x1, e2 = y2 - x2;
    // n1 = normalized(cross(y - x, c - x))
    const double a0 = C[0][i] - x0, a1 = C[1][i] - x1, a2 = C[2][i] - x2;
    const double k0 = e1 * a2 - e2 * a1, k1 = e2 * a0 - e0 * a2, k2 = e0 * a1 - e1 * a0;
    const double q1 = k0 * k0 + k1 * k1 + k2 * k2;
    const double r1 = 1.0 / std::sqrt(q1);
    const double u0 = k0 * r1, u1 = k1 * r1, u2 = k2 * r1;
    // n2 = normalized(cross(x - y, d - y))
    const double f0 = x0 - y0, f1 = x1 - y1, f2 = x2 - y2;
    const double g0 = D[0][i] - y0, g1 = D[1][i] - y1, g2 = D[2][i] - y2;
    const double h0 = f1 * g2 - f2 * g1, h1 = f2 * g0 - f0 * g2, h2 = f0 * g1 - f1 * g0;
    const double q2 = h0 * h0 + h1 * h1 + h2 * h2;
    const double r2 = 1.0 / std::sqrt(q2);
    const double v0 = h0 * r2, v1 = h1 * r2, v2 = h2 * r2;
    // normal = normalized(n1 + n2)
    const double s0 = u0 + v0, s1 = u1 + v1, s2 = u2 + v2;
    const double len = std::sqrt(s0 * s0 + s1 * s1 + s2 * s2);
    const double rl = 1.0 / len;
    const double n0 = s0 * rl, n1 = s1 * rl, n2 = s2 * rl;
    // tangent = normalized(edge - dot(edge, normal) normal)
    const double en = e0 * n0 + e1 * n1 + e2 * n2;
    const double t0 = e0 - n0 * en, t1 = e1 - n1 * en, t2 = e2 - n2 * en;
    const double tt = t0 * t0 + t1 * t1 + t2 * t2;
    const double ee = e0 * e0 + e1 * e1 + e2 * e2;
    const double rt = 1.0 / std::sqrt(tt);
    const double w0 = t0 * rt, w1 = t1 * rt, w2 = t2 * rt;
    // bitangent = normal x tangent
    const double b0 = n1 * w2 - n2 * w1, b1 = n2 * w0 - n0 * w2, b2 = n0 * w1 - n1 * w0;
    // Without short-circuits (&, not &&): no branch in the loop.
    const bool ok = (q1 > 0.0) & (q2 > 0.0) & (len > 1e-6) & (len <= DBL_MAX) &
                    (tt >= kTangentRatio2 * ee) & (ee >= kMinEdge2) & (tt <= DBL_MAX);
    // The base point: the prediction, its normal part, or the midpoint on a crease.
    double p0 = P[0][i], p1 = P[1][i], p2 = P[2][i];
    const double m0 = (x0 + y0) * 0.5, m1 = (x1 + y1) * 0.5, m2 = (x2 + y2) * 0.5;
    if (kNormalPart) {
      const double off = (p0 - m0) * n0 + (p1 - m1) * n1 + (p2 - m2) * n2;
      p0 = m0 + n0 * off;
      p1 = m1 + n1 * off;
      p2 = m2 + n2 * off;
    }
    if (kCrease) {
      const bool creased = u0 * v0 + u1 * v1 + u2 * v2 < kCreaseCosine;
      p0 = select(creased, m0, p0);
      p1 = select(creased, m1, p1);
      p2 = select(creased, m2, p2);
    }
    // to_world(frame, local) + p
    const double l0 = L[0][i], l1 = L[1][i], l2 = L[2][i];
    O[0][i] = (n0 * l0 + w0 * l1 + b0 * l2) + p0;
    O[1][i] = (n1 * l0 + w1 * l1 + b1 * l2) + p1;
    O[2][i] = (n2 * l0 + w2 * l1 + b2 * l2) + p2;
    b->ok[i] = ok ? 1.0 : 0.0;
  }
}

SEMIWAVE_LANE_CLONES void finish_plain(VertexBatch* b) { finish_lanes<false, false>(b); }
SEMIWAVE_LANE_CLONES void finish_normal(VertexBatch* b) { finish_lanes<true, false>(b); }
SEMIWAVE_LANE_CLONES void finish_normal_crease(VertexBatch* b) { finish_lanes<true, true>(b); }
SEMIWAVE_LANE_CLONES void finish_crease(VertexBatch* b) { finish_lanes<false, true>(b); }

}  // namespace

void finish_batch(const FinishRule& rule, VertexBatch* batch) {
  if (rule.normal_part) {
    rule.crease ? finish_normal_crease(batch) : finish_normal(batch);
  } else {
    rule.crease ? finish_crease(batch) : finish_plain(batch);
  }
}

Vec3 finish_vertex(const FinishRule& rule, const Vec3& x, const Vec3& y, const Vec3& c,
                   const Vec3* d, const Vec3& p, const Vec3& local) {
  const LocalFrame frame = local_frame(x, y, c, d);
  Vec3 base = p;
  if (rule.crease && d != nullptr && is_crease_edge(x, y, c, *d)) {
    base = 0.5 * (x + y);
  } else if (rule.normal_part) {
    const Vec3 mid = 0.5 * (x + y);
    base = mid + dot(p - mid, frame.normal) * frame.normal;
  }
  Vec3 out = to_world(frame, local);
  out += base;
  return out;
}

}  // namespace semiwave
