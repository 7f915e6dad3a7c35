// Base domains of the real meshes, built once per test process and shared by the test cases.
#pragma once

#include <string>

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

}  // namespace semiwave::test
