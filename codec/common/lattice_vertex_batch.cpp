#include "codec/common/lattice_vertex_batch.h"

#include <cfloat>
#include <cmath>
#include <cstring>

#include "codec/common/local_frame.h"

// x86-64 GCC: AVX-512F and AVX2 clones of the lane loops, picked at load time, next to the
// SSE2 baseline (the same operations on 8 or 4 lanes instead of 2; the build never contracts
// to FMA). The square roots and divisions bound the loop: on this Zen 4 a 512-bit one costs
// about what a 256-bit one does, and bench-decode on camel gave 57 against 52 M triangles/s.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__)
#define SEMIWAVE_LANE_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define SEMIWAVE_LANE_CLONES
#endif
// The lanes read the face's positions and write only LaneOutput: no dependence between
// iterations (GCC would otherwise give up on the butterfly's 24 input streams).
#if defined(__GNUC__) && !defined(__clang__)
#define SEMIWAVE_INDEPENDENT_ITERATIONS _Pragma("GCC ivdep")
#elif defined(__clang__) && (!defined(__wasm__) || defined(__wasm_simd128__))
// (wasm32 without simd128 has no vectors: clang would warn that the loop stays scalar)
#define SEMIWAVE_INDEPENDENT_ITERATIONS _Pragma("clang loop vectorize(assume_safety)")
#else
#define SEMIWAVE_INDEPENDENT_ITERATIONS
#endif

namespace semiwave {
namespace {

// Without SIMD (the default wasm32 build) the lanes run one at a time: one loop per rule
// instead of four keeps the module small.
#if defined(__wasm__) && !defined(__wasm_simd128__)
constexpr bool kLoopVariants = false;
#else
constexpr bool kLoopVariants = true;
#endif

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

using Stencil = LaneRule::Stencil;

// The 24 input streams of a run: coordinate j of point k of lane i at at[k][j][i * step].
struct Streams {
  const double* at[kLanePoints][3];
};

// Coordinate j of lane i's prediction, the terms in the spec's order from P = 0 (so that a
// lone -0 term still gives +0, as in the scalar sum).
template <Stencil kStencil>
inline __attribute__((always_inline)) double predict(const Streams& s, int j, ptrdiff_t i) {
  const auto at = [&](LanePoint k) { return s.at[k][j][i]; };
  double p = 0.0;
  if (kStencil == Stencil::kLinear) {
    p += at(kLaneX) * 0.5;
    p += at(kLaneY) * 0.5;
  } else if (kStencil == Stencil::kLoop) {
    p += at(kLaneX) * 0.375;
    p += at(kLaneY) * 0.375;
    p += at(kLaneC) * 0.125;
    p += at(kLaneD) * 0.125;
  } else {
    p += at(kLaneX) * 0.5;
    p += at(kLaneY) * 0.5;
    p += at(kLaneC) * 0.125;
    p += at(kLaneD) * 0.125;
    p += at(kLaneW1) * (-1.0 / 16.0);
    p += at(kLaneW2) * (-1.0 / 16.0);
    p += at(kLaneW3) * (-1.0 / 16.0);
    p += at(kLaneW4) * (-1.0 / 16.0);
  }
  return p;
}

// normalized(cross(b - a, c - a)) as first_face_normal computes it, when its squared
// length *q is positive.
inline __attribute__((always_inline)) void unit_normal(const double (&a)[3], const double (&b)[3],
                                                       const double (&c)[3], double (&n)[3],
                                                       double* q) {
  const double e0 = b[0] - a[0], e1 = b[1] - a[1], e2 = b[2] - a[2];
  const double f0 = c[0] - a[0], f1 = c[1] - a[1], f2 = c[2] - a[2];
  const double k0 = e1 * f2 - e2 * f1, k1 = e2 * f0 - e0 * f2, k2 = e0 * f1 - e1 * f0;
  *q = k0 * k0 + k1 * k1 + k2 * k2;
  const double r = 1.0 / std::sqrt(*q);
  n[0] = k0 * r;
  n[1] = k1 * r;
  n[2] = k2 * r;
}

// One loop body for unit and other steps: `kUnit` lets the compiler see contiguous loads.
template <Stencil kStencil, bool kNormalPart, bool kCrease, bool kUnit, bool kGiven, bool kZero>
inline __attribute__((always_inline)) void finish_lanes(const Streams& s, int count, int step,
                                                        LaneOutput* __restrict o) {
  SEMIWAVE_INDEPENDENT_ITERATIONS
  for (int lane = 0; lane < count; ++lane) {
    const ptrdiff_t i = kUnit ? lane : ptrdiff_t{lane} * step;
    const double x[3] = {s.at[kLaneX][0][i], s.at[kLaneX][1][i], s.at[kLaneX][2][i]};
    const double y[3] = {s.at[kLaneY][0][i], s.at[kLaneY][1][i], s.at[kLaneY][2][i]};
    const double c[3] = {s.at[kLaneC][0][i], s.at[kLaneC][1][i], s.at[kLaneC][2][i]};
    const double d[3] = {s.at[kLaneD][0][i], s.at[kLaneD][1][i], s.at[kLaneD][2][i]};
    const double x0 = x[0], x1 = x[1], x2 = x[2], y0 = y[0], y1 = y[1], y2 = y[2];
    const double e0 = y0 - x0, e1 = y1 - x1, e2 = y2 - x2;  // edge = y - x
    // n1 = normalized(cross(y - x, c - x)), n2 = normalized(cross(x - y, d - y))
    double u[3], v[3], q1, q2;
    unit_normal(x, y, c, u, &q1);
    unit_normal(y, x, d, v, &q2);
    const double u0 = u[0], u1 = u[1], u2 = u[2], v0 = v[0], v1 = v[1], v2 = v[2];
    // normal = normalized(n1 + n2)
    const double s0 = u0 + v0, s1 = u1 + v1, s2 = u2 + v2;
    const double len = std::sqrt(s0 * s0 + s1 * s1 + s2 * s2);
    const double rl = 1.0 / len;
    const double n0 = s0 * rl, n1 = s1 * rl, n2 = s2 * rl;
    // Without short-circuits (&, not &&): no branch in the loop.
    bool ok = (q1 > 0.0) & (q2 > 0.0) & (len > 1e-6) & (len <= DBL_MAX);
    double w0 = 0, w1 = 0, w2 = 0, b0 = 0, b1 = 0, b2 = 0;
    if (!kZero) {
      // tangent = normalized(edge - dot(edge, normal) normal)
      const double en = e0 * n0 + e1 * n1 + e2 * n2;
      const double t0 = e0 - n0 * en, t1 = e1 - n1 * en, t2 = e2 - n2 * en;
      const double tt = t0 * t0 + t1 * t1 + t2 * t2;
      const double ee = e0 * e0 + e1 * e1 + e2 * e2;
      const double rt = 1.0 / std::sqrt(tt);
      w0 = t0 * rt, w1 = t1 * rt, w2 = t2 * rt;
      // bitangent = normal x tangent
      b0 = n1 * w2 - n2 * w1, b1 = n2 * w0 - n0 * w2, b2 = n0 * w1 - n1 * w0;
      ok = ok & (tt >= kTangentRatio2 * ee) & (ee >= kMinEdge2) & (tt <= DBL_MAX);
    }
    // The base point: the prediction, its normal part, or the midpoint on a crease.
    double p0 = predict<kStencil>(s, 0, i), p1 = predict<kStencil>(s, 1, i),
           p2 = predict<kStencil>(s, 2, i);
    if (kGiven) {
      const bool given = o->given[lane] != 0.0;
      p0 = select(given, o->p[0][lane], p0);
      p1 = select(given, o->p[1][lane], p1);
      p2 = select(given, o->p[2][lane], p2);
    }
    o->p[0][lane] = p0;
    o->p[1][lane] = p1;
    o->p[2][lane] = p2;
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
    // to_world(frame, local) + base point; with zero detail +-0 + p = p where p != 0.
    double out0 = p0, out1 = p1, out2 = p2;
    if (kZero) {
      ok = ok & (p0 != 0.0) & (p1 != 0.0) & (p2 != 0.0);
    } else {
      const double l0 = o->local[0][lane], l1 = o->local[1][lane], l2 = o->local[2][lane];
      out0 = (n0 * l0 + w0 * l1 + b0 * l2) + p0;
      out1 = (n1 * l0 + w1 * l1 + b1 * l2) + p1;
      out2 = (n2 * l0 + w2 * l1 + b2 * l2) + p2;
    }
    o->out[0][lane] = out0;
    o->out[1][lane] = out1;
    o->out[2][lane] = out2;
    const bool finite =
        (std::fabs(out0) <= DBL_MAX) & (std::fabs(out1) <= DBL_MAX) & (std::fabs(out2) <= DBL_MAX);
    o->ok[lane] = (ok & finite) ? 1.0 : 0.0;
  }
}

template <Stencil kStencil, bool kNormalPart, bool kCrease, bool kZero>
inline __attribute__((always_inline)) void finish_steps(const Streams& s, const LaneRun& run,
                                                        LaneOutput* o) {
  // Given predictions come only near base vertices and boundaries: a few rows of a face.
  if constexpr (!kLoopVariants) {
    finish_lanes<kStencil, kNormalPart, kCrease, false, true, kZero>(s, run.count, run.step, o);
  } else if (run.step == 1) {
    if (run.given) {
      finish_lanes<kStencil, kNormalPart, kCrease, true, true, kZero>(s, run.count, 1, o);
    } else {
      finish_lanes<kStencil, kNormalPart, kCrease, true, false, kZero>(s, run.count, 1, o);
    }
  } else if (run.given) {
    finish_lanes<kStencil, kNormalPart, kCrease, false, true, kZero>(s, run.count, run.step, o);
  } else {
    finish_lanes<kStencil, kNormalPart, kCrease, false, false, kZero>(s, run.count, run.step, o);
  }
}

template <Stencil kStencil, bool kNormalPart, bool kCrease>
inline __attribute__((always_inline)) void finish_any(const LaneRun& run, LaneOutput* o) {
  Streams s;
  for (int k = 0; k < kLanePoints; ++k)
    for (int j = 0; j < 3; ++j)
      s.at[k][j] = run.positions + j * run.cells + run.first + run.offset[k];
  if (run.zero_detail) {
    finish_steps<kStencil, kNormalPart, kCrease, true>(s, run, o);
  } else {
    finish_steps<kStencil, kNormalPart, kCrease, false>(s, run, o);
  }
}

// The transforms' combinations (linear and butterfly have no crease variant without the
// normal part).
SEMIWAVE_LANE_CLONES void finish_linear(const LaneRun& r, LaneOutput* o) {
  finish_any<Stencil::kLinear, false, false>(r, o);
}
SEMIWAVE_LANE_CLONES void finish_loop(const LaneRun& r, LaneOutput* o) {
  finish_any<Stencil::kLoop, false, false>(r, o);
}
SEMIWAVE_LANE_CLONES void finish_loop_crease(const LaneRun& r, LaneOutput* o) {
  finish_any<Stencil::kLoop, false, true>(r, o);
}
SEMIWAVE_LANE_CLONES void finish_butterfly(const LaneRun& r, LaneOutput* o) {
  finish_any<Stencil::kButterfly, false, false>(r, o);
}
SEMIWAVE_LANE_CLONES void finish_butterfly_normal(const LaneRun& r, LaneOutput* o) {
  finish_any<Stencil::kButterfly, true, false>(r, o);
}
SEMIWAVE_LANE_CLONES void finish_butterfly_normal_crease(const LaneRun& r, LaneOutput* o) {
  finish_any<Stencil::kButterfly, true, true>(r, o);
}

}  // namespace

void finish_run(const LaneRule& rule, const LaneRun& run, LaneOutput* output) {
  switch (rule.stencil) {
    case Stencil::kLinear:
      return finish_linear(run, output);
    case Stencil::kLoop:
      return rule.crease ? finish_loop_crease(run, output) : finish_loop(run, output);
    case Stencil::kButterfly:
      if (!rule.normal_part) return finish_butterfly(run, output);
      return rule.crease ? finish_butterfly_normal_crease(run, output)
                         : finish_butterfly_normal(run, output);
  }
}

Vec3 finish_vertex(const LaneRule& rule, const Vec3& x, const Vec3& y, const Vec3& c, const Vec3* d,
                   const Vec3& p, const Vec3& local) {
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
