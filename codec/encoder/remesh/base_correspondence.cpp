#include "codec/encoder/remesh/base_correspondence.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace semiwave {

BaseFaceMap identity_face_map(size_t face_count) {
  BaseFaceMap map;
  map.domain_face.resize(face_count);
  map.corner.assign(face_count, {0, 1, 2});
  for (size_t f = 0; f < face_count; ++f) map.domain_face[f] = static_cast<uint32_t>(f);
  return map;
}

Result<BaseFaceMap> match_base_meshes(const TriMesh& domain_base, const TriMesh& decoded,
                                      double tolerance) {
  const size_t n = domain_base.positions.size();
  if (decoded.positions.size() != n || decoded.triangles.size() != domain_base.triangles.size()) {
    return Status(StatusCode::kInternal,
                  "decoded base mesh has " + std::to_string(decoded.positions.size()) +
                      " vertices and " + std::to_string(decoded.triangles.size()) +
                      " faces, expected " + std::to_string(n) + " and " +
                      std::to_string(domain_base.triangles.size()));
  }
  // Nearest domain vertex for each decoded vertex, through a sort on x (base meshes are small;
  // this stays O(n log n + n k) for well-spread sites).
  std::vector<uint32_t> by_x(n);
  for (uint32_t i = 0; i < n; ++i) by_x[i] = i;
  std::sort(by_x.begin(), by_x.end(), [&](uint32_t a, uint32_t b) {
    return domain_base.positions[a].x < domain_base.positions[b].x;
  });
  std::vector<uint32_t> to_domain_vertex(n);
  std::vector<char> taken(n, 0);
  for (uint32_t i = 0; i < n; ++i) {
    const Vec3& p = decoded.positions[i];
    auto lo =
        std::lower_bound(by_x.begin(), by_x.end(), p.x - tolerance,
                         [&](uint32_t a, double x) { return domain_base.positions[a].x < x; });
    uint32_t best = UINT32_MAX;
    double best_d = tolerance * tolerance;
    for (auto it = lo; it != by_x.end() && domain_base.positions[*it].x <= p.x + tolerance; ++it) {
      const double d = squared_norm(domain_base.positions[*it] - p);
      if (d <= best_d) {
        best_d = d;
        best = *it;
      }
    }
    if (best == UINT32_MAX || taken[best]) {
      return Status(StatusCode::kInternal, "decoded base vertex " + std::to_string(i) +
                                               " matches no unique base-domain vertex within " +
                                               std::to_string(tolerance));
    }
    taken[best] = 1;
    to_domain_vertex[i] = best;
  }
  std::map<std::array<uint32_t, 3>, uint32_t> domain_faces;  // key: rotated so the min is first
  auto rotate_min_first = [](Triangle t) {
    while (t[0] > t[1] || t[0] > t[2]) t = {t[1], t[2], t[0]};
    return t;
  };
  for (uint32_t f = 0; f < domain_base.triangles.size(); ++f) {
    domain_faces.emplace(rotate_min_first(domain_base.triangles[f]), f);
  }
  BaseFaceMap map;
  map.domain_face.resize(decoded.triangles.size());
  map.corner.resize(decoded.triangles.size());
  std::vector<char> used(domain_base.triangles.size(), 0);
  for (uint32_t f = 0; f < decoded.triangles.size(); ++f) {
    Triangle t;
    for (int k = 0; k < 3; ++k) t[k] = to_domain_vertex[decoded.triangles[f][k]];
    auto it = domain_faces.find(rotate_min_first(t));
    if (it == domain_faces.end() || used[it->second]) {
      return Status(StatusCode::kInternal,
                    "decoded base face " + std::to_string(f) +
                        " is not a base-domain face with the same orientation");
    }
    used[it->second] = 1;
    map.domain_face[f] = it->second;
    const Triangle& d = domain_base.triangles[it->second];
    for (int k = 0; k < 3; ++k) {
      for (uint8_t c = 0; c < 3; ++c) {
        if (d[c] == t[k]) map.corner[f][k] = c;
      }
    }
  }
  return map;
}

DomainPoint to_domain(const BaseFaceMap& map, const DomainPoint& p) {
  const double b[3] = {1.0 - p.u - p.v, p.u, p.v};
  double d[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k < 3; ++k) d[map.corner[p.face][k]] = b[k];
  return {map.domain_face[p.face], d[1], d[2]};
}

}  // namespace semiwave
