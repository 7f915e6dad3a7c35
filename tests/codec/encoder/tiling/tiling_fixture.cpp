#include "tests/codec/encoder/tiling/tiling_fixture.h"

#include <catch2/catch.hpp>
#include <chrono>
#include <ctime>
#include <map>
#include <memory>

#include "codec/encoder/mesh/mesh_io.h"
#include "tests/support/test_data.h"

namespace semiwave::test {

const TiledMesh& tiled_real_mesh(const std::string& name) {
  static std::map<std::string, std::unique_ptr<TiledMesh>> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return *it->second;
  auto tiled = std::make_unique<TiledMesh>();
  tiled->name = name;
  Result<TriMesh> mesh = read_mesh(real_mesh(name));
  INFO(name << ": " << mesh.status().to_string());
  REQUIRE(mesh.is_ok());
  tiled->mesh = std::move(mesh).value();
  auto adjacency = HalfedgeConnectivity::build(tiled->mesh.vertex_count(), tiled->mesh.triangles);
  REQUIRE(adjacency.is_ok());
  tiled->adjacency = std::move(adjacency).value();
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  Result<Tiling> tiling = build_voronoi_tiling(tiled->mesh, tiled->adjacency, TilingOptions{});
  tiled->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  tiled->cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  INFO(name << ": " << tiling.status().to_string());
  REQUIRE(tiling.is_ok());
  tiled->tiling = std::move(tiling).value();
  return *cache.emplace(name, std::move(tiled)).first->second;
}

}  // namespace semiwave::test
