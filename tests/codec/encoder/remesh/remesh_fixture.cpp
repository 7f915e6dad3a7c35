#include "tests/codec/encoder/remesh/remesh_fixture.h"

#include <catch2/catch.hpp>
#include <map>
#include <memory>

#include "codec/encoder/mesh/mesh_io.h"
#include "tests/support/test_data.h"

namespace semiwave::test {

const DomainFixture& domain_fixture(const std::string& name) {
  static std::map<std::string, std::unique_ptr<DomainFixture>> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return *it->second;
  auto input = read_mesh(real_mesh(name));
  REQUIRE(input.is_ok());
  auto domain = build_base_domain(input.value());
  INFO(name << ": " << domain.status().to_string());
  REQUIRE(domain.is_ok());
  auto fixture =
      std::make_unique<DomainFixture>(std::move(input).value(), std::move(domain).value());
  return *cache.emplace(name, std::move(fixture)).first->second;
}

}  // namespace semiwave::test
