// The local frame a detail vector is expressed in (spec/ALGORITHM-wavelet.md, "Frame of o"),
// inline because the decoder computes one per new vertex: inlining lets the compiler overlap
// the square roots and divisions of neighbouring vertices, and changes no operation or its
// order (the build uses -ffp-contract=off). Standard library only (decoder side).
#pragma once

#include <cmath>

#include "codec/common/vec3.h"

namespace semiwave {

// Orthonormal frame of one detail vector: local (x, y, z) = (normal, tangent, bitangent).
struct LocalFrame {
  Vec3 normal, tangent, bitangent;
};
inline Vec3 to_world(const LocalFrame& f, const Vec3& local) {
  return local.x * f.normal + local.y * f.tangent + local.z * f.bitangent;
}
inline Vec3 to_local(const LocalFrame& f, const Vec3& world) {
  return {dot(world, f.normal), dot(world, f.tangent), dot(world, f.bitangent)};
}

// Crease threshold: cos(45 degrees) as the double nearest sqrt(1/2) (frozen, spec/FORMAT.md 6;
// 20, 30 and 60 degrees measured in section 9.6).
inline constexpr double kCreaseCosine = 0.7071067811865476;

// The coordinate axis least aligned with unit vector n (ties: lowest axis), a deterministic
// helper for degenerate frames.
inline Vec3 least_aligned_axis(const Vec3& n) {
  const double ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
  if (ax <= ay && ax <= az) return {1, 0, 0};
  if (ay <= az) return {0, 1, 0};
  return {0, 0, 1};
}

// The unit normals of faces (x, y, c) and (y, x, d) as local_frame and is_crease_edge use them.
inline Vec3 first_face_normal(const Vec3& x, const Vec3& y, const Vec3& c) {
  return normalized(cross(y - x, c - x));
}
inline Vec3 second_face_normal(const Vec3& x, const Vec3& y, const Vec3& d) {
  return normalized(cross(x - y, d - y));
}

// Frame of a new vertex on coarse halfedge x -> y of face (x, y, c); d is the vertex
// opposite in the twin face (y, x, d), or nullptr on a boundary edge. normal = normalized sum
// of the two unit face normals; tangent = x -> y made orthogonal to it; bitangent = n x t.
// Degenerate input falls back deterministically (one face's normal; then a coordinate axis).
inline LocalFrame local_frame(const Vec3& x, const Vec3& y, const Vec3& c, const Vec3* d) {
  const Vec3 edge = y - x;
  const Vec3 n1 = first_face_normal(x, y, c);
  const Vec3 n2 = d ? second_face_normal(x, y, *d) : Vec3{};
  Vec3 n = n1 + n2;
  const double len = norm(n);
  bool have_normal = true;
  if (len > 1e-6 && std::isfinite(len)) {
    n = (1.0 / len) * n;
  } else if (squared_norm(n1) > 0.0) {  // folded pair or boundary: one face decides
    n = n1;
  } else if (squared_norm(n2) > 0.0) {
    n = n2;
  } else {
    have_normal = false;
  }
  LocalFrame f;
  if (!have_normal) {
    const Vec3 t = normalized(edge);
    if (squared_norm(t) == 0.0 || !is_finite(t)) {
      f.normal = {0, 0, 1};
      f.tangent = {1, 0, 0};
    } else {
      f.tangent = t;
      f.normal = normalized(cross(t, least_aligned_axis(t)));
    }
  } else {
    f.normal = n;
    Vec3 t = edge - dot(edge, n) * n;
    const double tl = norm(t);
    if (!(tl > 1e-12 * norm(edge)) || !std::isfinite(tl)) {
      const Vec3 axis = least_aligned_axis(n);
      t = axis - dot(axis, n) * n;
      f.tangent = normalized(t);
    } else {
      f.tangent = (1.0 / tl) * t;
    }
  }
  f.bitangent = cross(f.normal, f.tangent);
  return f;
}

// Whether interior coarse edge x -> y between faces (x, y, c) and (y, x, d) is a crease: with
// n1, n2 the unit face normals exactly as local_frame computes them,
// dot(n1, n2) < kCreaseCosine (a degenerate face, normal 0, makes a crease).
inline bool is_crease_edge(const Vec3& x, const Vec3& y, const Vec3& c, const Vec3& d) {
  return dot(first_face_normal(x, y, c), second_face_normal(x, y, d)) < kCreaseCosine;
}

}  // namespace semiwave
