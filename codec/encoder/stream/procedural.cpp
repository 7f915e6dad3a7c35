#include "codec/encoder/stream/procedural.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "codec/common/semi_regular.h"

namespace semiwave::stream {

TriMesh procedural_base_mesh(int splits) {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  TriMesh m;
  m.positions = {{-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0},
                 {0, -1, phi}, {0, 1, phi}, {0, -1, -phi}, {0, 1, -phi},
                 {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  const double radius = norm(m.positions[0]);
  for (int s = 0; s < splits; ++s) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
    auto midpoint = [&](uint32_t a, uint32_t b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      const Vec3 p = normalized(0.5 * (m.positions[a] + m.positions[b])) * radius;
      m.positions.push_back(p);
      const auto id = static_cast<uint32_t>(m.positions.size() - 1);
      mid.emplace(key, id);
      return id;
    };
    std::vector<Triangle> next;
    for (const Triangle& t : m.triangles) {
      const uint32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]),
                     ca = midpoint(t[2], t[0]);
      next.push_back({t[0], ab, ca});
      next.push_back({ab, t[1], bc});
      next.push_back({ca, bc, t[2]});
      next.push_back({ab, bc, ca});
    }
    m.triangles = std::move(next);
  }
  return m;
}

Vec3 procedural_surface_point(const Vec3& p) {
  const Vec3 n = normalized(p);
  const double bump = 0.15 * n.x * n.y * n.z + 0.1 * (n.x * n.x - n.y * n.y) + 0.05 * n.z;
  return (2.0 * (1.0 + bump)) * n;
}

Result<StreamInput> procedural_stream_input(const StreamOptions& options, int base_splits,
                                            const BaseMeshCoderOptions& base_options,
                                            int coarse_base_bits) {
  TriMesh surface_base = procedural_base_mesh(base_splits);
  for (Vec3& p : surface_base.positions) p = procedural_surface_point(p);  // base on the surface
  Result<CodedBaseMesh> coded = encode_base_mesh(surface_base, base_options);
  if (!coded.is_ok()) return coded.status();
  StreamInput input;
  if (coarse_base_bits > 0) {
    Result<BaseRefinement> r =
        code_coarse_base(surface_base, base_options, coarse_base_bits, &coded.value());
    if (!r.is_ok()) return r.status();
    input.base_refinement = std::move(r).value();
  }
  input.base = std::move(coded).value();
  input.options = options;
  const TriMesh& base = input.base.decoded;
  auto hierarchy = SemiRegularHierarchy::build(static_cast<uint32_t>(base.positions.size()),
                                               base.triangles, options.levels);
  if (!hierarchy.is_ok()) return hierarchy.status();
  const auto& points = hierarchy.value().domain_points();
  input.target.resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const DomainPoint& d = points[i];
    const Triangle& t = base.triangles[d.face];
    const Vec3 p = (1.0 - d.u - d.v) * base.positions[t[0]] + d.u * base.positions[t[1]] +
                   d.v * base.positions[t[2]];
    input.target[i] = procedural_surface_point(p);
  }
  input.bbox = bounding_box(input.target);
  return input;
}

}  // namespace semiwave::stream
