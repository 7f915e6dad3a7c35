// Procedural semi-regular meshes for the wavelet tests: a base mesh, its hierarchy, and
// finest-level positions sampled from a smooth surface over it.
#pragma once

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "codec/common/semi_regular.h"
#include "codec/common/tri_mesh.h"
#include "tests/support/procedural_meshes.h"

namespace semiwave::test {

struct ProceduralSurface {
  std::string name;
  TriMesh base;  // base positions = the finest positions of the base vertices
  SemiRegularHierarchy hierarchy;
  std::vector<Vec3> finest;
};

inline Vec3 flat_point(const TriMesh& base, const DomainPoint& p) {
  const Triangle& t = base.triangles[p.face];
  return (1.0 - p.u - p.v) * base.positions[t[0]] + p.u * base.positions[t[1]] +
         p.v * base.positions[t[2]];
}

enum class Surface { kSphere, kTorus, kHeightField };

// kSphere: icosahedron base, points on the unit sphere. kTorus: a 6x4 torus base, points on
// the torus (R = 1, r = 0.35). kHeightField: a 3x3 planar grid base (one boundary),
// z = 0.15 sin(3x) cos(2y).
inline ProceduralSurface make_surface(Surface kind, int levels) {
  ProceduralSurface s;
  TriMesh base;
  switch (kind) {
    case Surface::kSphere:
      base = icosphere(0);
      s.name = "sphere";
      break;
    case Surface::kTorus:
      base = torus(6, 4);
      s.name = "torus";
      break;
    case Surface::kHeightField:
      base = planar_grid(3, 3);
      s.name = "height field";
      break;
  }
  auto h = SemiRegularHierarchy::build(static_cast<uint32_t>(base.positions.size()), base.triangles,
                                       levels);
  REQUIRE(h.is_ok());
  s.hierarchy = std::move(h).value();
  auto surface = [kind](Vec3 p) {
    switch (kind) {
      case Surface::kSphere:
        return normalized(p);
      case Surface::kTorus: {
        const Vec3 ring = normalized(Vec3{p.x, p.y, 0.0});
        return ring + 0.35 * normalized(p - ring);
      }
      case Surface::kHeightField:
        return Vec3{p.x, p.y, 0.15 * std::sin(3 * p.x) * std::cos(2 * p.y)};
    }
    return p;
  };
  for (const DomainPoint& d : s.hierarchy.domain_points())
    s.finest.push_back(surface(flat_point(base, d)));
  s.base = base;
  for (size_t v = 0; v < base.positions.size(); ++v) s.base.positions[v] = s.finest[v];
  return s;
}

inline void perturb(std::vector<Vec3>* points, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (Vec3& p : *points) p += Vec3{u(rng), u(rng), u(rng)};
}

inline double bbox_diagonal(const std::vector<Vec3>& p) { return bounding_box(p).diagonal(); }

}  // namespace semiwave::test
