// A real mesh through the base domain and the parametric remesher, as the wavelet tests use
// it: the hierarchy (on the base domain's base, no Draco) and the finest level's positions.
#pragma once

#include <catch2/catch.hpp>
#include <string>
#include <utility>
#include <vector>

#include "codec/common/semi_regular.h"
#include "codec/encoder/base_domain/base_domain.h"
#include "codec/encoder/base_domain/surface_locator.h"
#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/remesh/remesh.h"
#include "tests/support/test_data.h"

namespace semiwave::test {

struct RealRemesh {
  SemiRegularHierarchy hierarchy;
  std::vector<Vec3> finest;
};

inline RealRemesh real_remesh(const std::string& name, int levels) {
  auto input = read_mesh(real_mesh(name));
  REQUIRE(input.is_ok());
  auto domain = build_base_domain(input.value());
  REQUIRE(domain.is_ok());
  const BaseDomain& d = domain.value();
  const SurfaceLocator locator(d);
  auto h = SemiRegularHierarchy::build(static_cast<uint32_t>(d.base.positions.size()),
                                       d.base.triangles, levels);
  REQUIRE(h.is_ok());
  auto r = remesh(d, locator, h.value(), identity_face_map(d.base.triangles.size()), {});
  REQUIRE(r.is_ok());
  return {std::move(h).value(), std::move(r).value().positions};
}

}  // namespace semiwave::test
