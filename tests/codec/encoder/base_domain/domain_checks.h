// Checks of the BaseDomain contract shared by the base-domain tests: the base mesh has the
// input's topology, every chart is bijective onto the canonical triangle, every input vertex maps
// back onto itself, and both sides of every shared base edge agree.
#pragma once

#include <catch2/catch.hpp>
#include <cmath>

#include "codec/common/halfedge.h"
#include "codec/encoder/base_domain/base_domain.h"
#include "codec/encoder/base_domain/surface_locator.h"

namespace semiwave::test {

struct Topology {
  uint32_t components = 0;
  size_t boundary_loops = 0;
  long genus = 0;
};

inline Topology topology_of(const TriMesh& mesh) {
  auto adjacency = HalfedgeConnectivity::build(mesh.vertex_count(), mesh.triangles);
  REQUIRE(adjacency.is_ok());
  const HalfedgeConnectivity& a = adjacency.value();
  Topology t;
  a.face_components(&t.components);
  t.boundary_loops = a.boundary_loops().size();
  long vertices = 0;
  for (uint32_t v = 0; v < a.vertex_count(); ++v) vertices += a.outgoing(v) != a.kInvalid;
  const long euler =
      vertices - static_cast<long>(a.edge_count()) + static_cast<long>(a.face_count());
  // Sum over components of (2 - 2g - b) = euler.
  t.genus = (2 * static_cast<long>(t.components) - static_cast<long>(t.boundary_loops) - euler) / 2;
  return t;
}

inline void check_domain(const TriMesh& input, const BaseDomain& domain) {
  const double diag = bounding_box(input.positions).diagonal();
  // The base mesh has the input's topology.
  const Topology in = topology_of(input), base = topology_of(domain.base);
  CHECK(base.components == in.components);
  CHECK(base.boundary_loops == in.boundary_loops);
  CHECK(base.genus == in.genus);
  REQUIRE(domain.charts.size() == domain.base.face_count());
  REQUIRE(domain.site_vertex.size() == domain.base.vertex_count());
  for (size_t s = 0; s < domain.site_vertex.size(); ++s) {
    if (domain.site_vertex[s] == kNoInputVertex) continue;  // a midpoint of a refined component
    REQUIRE(domain.base.positions[s] == input.positions[domain.site_vertex[s]]);
  }
  // Every chart is bijective onto the canonical triangle.
  size_t bad = 0;
  for (const Chart& chart : domain.charts) {
    REQUIRE(chart.uv.size() == chart.xyz.size());
    double area = 0;
    for (const Triangle& t : chart.triangles) {
      const double a =
          0.5 * cross(chart.uv[t[1]] - chart.uv[t[0]], chart.uv[t[2]] - chart.uv[t[0]]);
      bad += !(a > 0);
      area += a;
    }
    CHECK(area == Approx(0.5).margin(1e-9));
    for (const Vec2& q : chart.uv) {
      CHECK(q.x >= -1e-12);
      CHECK(q.y >= -1e-12);
      CHECK(q.x + q.y <= 1 + 1e-12);
    }
  }
  CHECK(bad == 0);
  const SurfaceLocator locator(domain);
  // Every input vertex maps back onto itself.
  REQUIRE(domain.vertex_map.size() == input.vertex_count());
  double worst = 0;
  for (size_t i = 0; i < input.vertex_count(); ++i) {
    worst = std::max(worst, distance(locator.evaluate(domain.vertex_map[i]), input.positions[i]));
  }
  CHECK(worst <= 1e-9 * diag);
  // A point on a shared base edge is the same surface point from both faces.
  auto adjacency = HalfedgeConnectivity::build(domain.base.vertex_count(), domain.base.triangles);
  REQUIRE(adjacency.is_ok());
  const HalfedgeConnectivity& ba = adjacency.value();
  const Vec2 corner[3] = {{0, 0}, {1, 0}, {0, 1}};
  double seam = 0;
  for (uint32_t e = 0; e < ba.edge_count(); ++e) {
    if (ba.is_boundary_edge(e)) continue;
    const uint32_t h = ba.edge_halfedge(e), t = ba.twin(h);
    for (int i = 1; i < 32; ++i) {
      const double s = i / 32.0;
      const Vec2 p = corner[h % 3] + s * (corner[(h % 3 + 1) % 3] - corner[h % 3]);
      const Vec2 q = corner[t % 3] + (1 - s) * (corner[(t % 3 + 1) % 3] - corner[t % 3]);
      const Vec3 x = locator.evaluate({h / 3, p.x, p.y}), y = locator.evaluate({t / 3, q.x, q.y});
      seam = std::max(seam, distance(x, y));
    }
  }
  CHECK(seam <= 1e-9 * diag);
}

}  // namespace semiwave::test
