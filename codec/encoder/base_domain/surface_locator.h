// Point location in the charts of a BaseDomain: a base-domain point (face, u, v) -> the point of
// the input surface the parameterization maps it to. Built once, queried millions of times.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/common/domain_point.h"
#include "codec/common/vec3.h"
#include "codec/encoder/base_domain/base_domain.h"

namespace semiwave {

class SurfaceLocator {
 public:
  // Keeps a pointer to domain.charts' elements: they must outlive the locator and not change
  // (moving the BaseDomain is fine, copying or resizing its charts is not).
  explicit SurfaceLocator(const BaseDomain& domain);

  // The point of the input surface at p. (u, v) is clamped into the canonical triangle
  // (u, v >= 0, u + v <= 1). Points on a base edge or vertex give the same surface point from
  // every face that holds them (up to rounding). p.face must be a valid base face.
  Vec3 evaluate(const DomainPoint& p) const;

  // Extension: the chart triangle holding p and p's barycentric coordinates in it (clamped to the
  // triangle when p falls in none, by rounding, so they are always >= 0 and sum to 1).
  struct Location {
    uint32_t triangle = 0;
    double bary[3] = {1, 0, 0};
  };
  Location locate(const DomainPoint& p) const;

 private:
  struct Grid {
    int resolution = 1;                // cells per side over [0, 1]^2
    std::vector<uint32_t> cell_start;  // resolution^2 + 1 offsets into cell_triangles
    std::vector<uint32_t> cell_triangles;
  };
  const Chart* charts_;
  std::vector<Grid> grids_;
};

}  // namespace semiwave
