// A bounding-volume hierarchy over one chart's surface triangles (their xyz), for the normal-mesh
// placement: which chart triangles a line pierces, and where on the chart a surface point lies.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/common/vec3.h"
#include "codec/encoder/base_domain/base_domain.h"

namespace semiwave {

class ChartBvh {
 public:
  // Keeps a pointer to `chart`: it must outlive the hierarchy and not change.
  explicit ChartBvh(const Chart& chart);

  struct Hit {
    uint32_t triangle = 0;
    double t = 0;         // along the line: origin + t * direction
    double bary[3] = {};  // in the chart triangle
  };
  // Every chart triangle the line origin + t * direction, |t| <= t_max, crosses (both sides,
  // no culling; a line through a shared edge may report both triangles). Deterministic order.
  void pierce(const Vec3& origin, const Vec3& direction, double t_max,
              std::vector<Hit>* hits) const;

  // The chart point nearest to p: its triangle and barycentric coordinates; squared distance in
  // *distance2. Precondition: the chart has a triangle.
  Hit closest(const Vec3& p, double* distance2) const;

  // The chart's uv at a hit.
  Vec2 uv(const Hit& h) const;
  Vec3 xyz(const Hit& h) const;

 private:
  struct Node {
    Vec3 lo, hi;
    uint32_t first = 0, count = 0;  // leaf: triangles order_[first .. first+count)
    uint32_t left = 0, right = 0;   // inner node (count == 0)
  };
  uint32_t build(uint32_t first, uint32_t count, std::vector<Vec3>* centroids);
  const Chart* chart_;
  std::vector<Node> nodes_;
  std::vector<uint32_t> order_;
};

}  // namespace semiwave
