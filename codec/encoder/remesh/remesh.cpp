#include "codec/encoder/remesh/remesh.h"

#include <chrono>
#include <cmath>
#include <string>

#include "codec/encoder/remesh/geometric_sampling.h"
#include "codec/encoder/remesh/normal_placement.h"

namespace semiwave {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Parametric: the dyadic points of every base face, through the point-location structure.
void place_parametric(const SurfaceLocator& locator, const SemiRegularHierarchy& hierarchy,
                      const BaseFaceMap& face_map, Remesh* out) {
  const std::vector<DomainPoint>& points = hierarchy.domain_points();
  out->positions.resize(points.size());
  out->level_seconds.assign(hierarchy.levels() + 1, 0.0);
  uint32_t first = 0;
  for (int level = 0; level <= hierarchy.levels(); ++level) {
    const auto start = std::chrono::steady_clock::now();
    for (uint32_t i = first; i < hierarchy.vertex_count(level); ++i) {
      out->positions[i] = locator.evaluate(to_domain(face_map, points[i]));
    }
    first = hierarchy.vertex_count(level);
    out->level_seconds[level] = seconds_since(start);
  }
}

}  // namespace

Result<Remesh> remesh(const BaseDomain& domain, const SurfaceLocator& locator,
                      const SemiRegularHierarchy& hierarchy, const BaseFaceMap& face_map,
                      const RemeshOptions& options) {
  if (face_map.domain_face.size() != hierarchy.base_face_count()) {
    return Status(StatusCode::kInvalidArgument,
                  "face map covers " + std::to_string(face_map.domain_face.size()) +
                      " faces, hierarchy has " + std::to_string(hierarchy.base_face_count()));
  }
  if (options.stretch_iterations < 0) {
    return Status(StatusCode::kInvalidArgument, "stretch_iterations must be >= 0");
  }
  if (options.geometric_levels < 0) {
    return Status(StatusCode::kInvalidArgument, "geometric_levels must be >= 0");
  }
  if (options.placement == RemeshPlacement::kNormal && !(options.normal_reach > 0)) {
    return Status(StatusCode::kInvalidArgument, "normal_reach must be > 0");
  }
  Remesh out;
  if (options.geometric_levels > 0) {
    GeometricSamplingStats stats;
    SEMIWAVE_RETURN_IF_ERROR(sample_geometric(
        domain, hierarchy, face_map, options.geometric_levels, &out.positions, &out.level_seconds,
        &stats, StretchRelaxation{options.stretch_iterations, options.stretch_threshold},
        options.parallel));
    out.subcharts = stats.subcharts;
    out.affine_fallbacks = stats.affine_fallbacks;
  } else {
    place_parametric(locator, hierarchy, face_map, &out);
  }
  if (options.placement == RemeshPlacement::kNormal) {
    NormalPlacementStats stats;
    SEMIWAVE_RETURN_IF_ERROR(place_normal(domain, hierarchy, face_map, options.geometric_levels + 1,
                                          options.normal_reach, &out.positions, &out.level_seconds,
                                          &stats));
    out.normal_pierced = stats.pierced;
    out.normal_missed = stats.missed;
    out.normal_flip_reverted = stats.flip_reverted;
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
