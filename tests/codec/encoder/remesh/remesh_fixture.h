// Base domains of the real meshes, built once per test process and shared by the test cases.
#pragma once

#include <string>
#include <vector>

#include "codec/common/semi_regular.h"
#include "codec/common/tri_mesh.h"
#include "codec/encoder/base_domain/base_domain.h"
#include "codec/encoder/base_domain/surface_locator.h"

namespace semiwave::test {

struct DomainFixture {
  TriMesh input;
  BaseDomain domain;
  SurfaceLocator locator;
  DomainFixture(TriMesh in, BaseDomain d)
      : input(std::move(in)), domain(std::move(d)), locator(domain) {}
};

// The input mesh `name` (a real mesh) and its default base domain; fails the test on error.
const DomainFixture& domain_fixture(const std::string& name);

// The hierarchy of J = `levels` over the domain's base mesh; fails the test on error.
SemiRegularHierarchy hierarchy_of(const BaseDomain& d, int levels);

// The largest distance from `positions` (all required finite) to the fixture's input surface,
// in absolute units.
double worst_distance_to_input(const DomainFixture& f, const std::vector<Vec3>& positions);

}  // namespace semiwave::test
