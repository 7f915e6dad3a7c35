#include "codec/encoder/remesh/remesh.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "codec/encoder/remesh/chart_segments.h"

namespace semiwave {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// `p` in the canonical coordinates of base face `face`, which must contain it (p lies on the
// shared edge or corner when p.face != face).
std::optional<Vec2> express_in_face(const TriMesh& base, const DomainPoint& p, uint32_t face) {
  if (p.face == face) return Vec2{p.u, p.v};
  const double b[3] = {1.0 - p.u - p.v, p.u, p.v};
  const Triangle& from = base.triangles[p.face];
  const Triangle& to = base.triangles[face];
  double w[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k < 3; ++k) {
    if (b[k] == 0.0) continue;
    int match = -1;
    for (int c = 0; c < 3; ++c) {
      if (to[c] == from[k]) match = c;
    }
    // A tiny weight at a corner the other face lacks is rounding on the shared edge.
    if (match < 0) {
      if (std::abs(b[k]) > 1e-12) return std::nullopt;
      continue;
    }
    w[match] = b[k];
  }
  return Vec2{w[1], w[2]};
}

}  // namespace

Result<Remesh> remesh(const BaseDomain& domain, const SurfaceLocator& locator,
                      const SemiRegularHierarchy& hierarchy, const BaseFaceMap& face_map,
                      const RemeshOptions& options) {
  if (face_map.domain_face.size() != hierarchy.base_face_count()) {
    return Status(StatusCode::kInvalidArgument, "face map covers " +
                                                    std::to_string(face_map.domain_face.size()) +
                                                    " faces, hierarchy has " +
                                                    std::to_string(hierarchy.base_face_count()));
  }
  if (options.geometric_levels < 0) {
    return Status(StatusCode::kInvalidArgument, "geometric_levels must be >= 0");
  }
  const int levels = hierarchy.levels();
  const std::vector<DomainPoint>& points = hierarchy.domain_points();
  Remesh out;
  out.positions.resize(points.size());
  out.locations.resize(points.size());
  out.level_seconds.assign(levels + 1, 0.0);

  auto start = std::chrono::steady_clock::now();
  for (uint32_t i = 0; i < hierarchy.vertex_count(0); ++i) {
    out.locations[i] = to_domain(face_map, points[i]);
    out.positions[i] = locator.evaluate(out.locations[i]);
  }
  out.level_seconds[0] = seconds_since(start);

  // Charts' segment grids, built on first use by a geometric level.
  std::vector<std::unique_ptr<ChartGrid>> grids(domain.charts.size());
  for (int level = 1; level <= levels; ++level) {
    start = std::chrono::steady_clock::now();
    const bool geometric = level <= options.geometric_levels;
    const auto& parents = hierarchy.parents(level);
    const uint32_t first = hierarchy.vertex_count(level - 1);
    for (uint32_t n = 0; n < parents.size(); ++n) {
      const uint32_t i = first + n;
      const uint32_t face = to_domain(face_map, points[i]).face;
      const auto a = express_in_face(domain.base, out.locations[parents[n][0]], face);
      const auto b = express_in_face(domain.base, out.locations[parents[n][1]], face);
      if (!a || !b) {
        return Status(StatusCode::kInternal, "level " + std::to_string(level) + " vertex " +
                                                 std::to_string(i) +
                                                 ": parent edge is not in base face " +
                                                 std::to_string(face));
      }
      std::optional<SurfaceCurvePoint> mid;
      if (geometric) {
        if (!grids[face]) grids[face] = std::make_unique<ChartGrid>(domain.charts[face]);
        mid = arclength_midpoint(*grids[face], *a, *b);
      }
      if (mid) {
        out.locations[i] = {face, mid->uv.x, mid->uv.y};
        out.positions[i] = mid->xyz;
      } else {
        const Vec2 m = 0.5 * (*a + *b);
        out.locations[i] = {face, m.x, m.y};
        out.positions[i] = locator.evaluate(out.locations[i]);
      }
    }
    out.level_seconds[level] = seconds_since(start);
  }
  return out;
}

TriMesh remesh_level(const Remesh& remesh, const SemiRegularHierarchy& hierarchy, int level) {
  TriMesh mesh;
  mesh.positions.assign(remesh.positions.begin(),
                        remesh.positions.begin() + hierarchy.vertex_count(level));
  mesh.triangles = hierarchy.triangles(level);
  return mesh;
}

}  // namespace semiwave
