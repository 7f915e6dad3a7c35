#include "tests/codec/encoder/tiling/tiling_fixture.h"

#include <catch2/catch.hpp>
#include <chrono>
#include <ctime>
#include <fstream>
#include <map>
#include <memory>

#include "tests/support/test_data.h"

namespace semiwave::test {

TriMesh read_off_exactly(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in.good());
  std::string magic;
  in >> magic;
  REQUIRE(magic == "OFF");
  size_t nv = 0, nf = 0, ne = 0;
  in >> nv >> nf >> ne;
  TriMesh mesh;
  mesh.positions.resize(nv);
  for (Vec3& p : mesh.positions) in >> p.x >> p.y >> p.z;
  mesh.triangles.resize(nf);
  for (Triangle& t : mesh.triangles) {
    int corners = 0;
    in >> corners >> t[0] >> t[1] >> t[2];
    REQUIRE(corners == 3);
  }
  REQUIRE(in.good());
  return mesh;
}

const TiledMesh& tiled_real_mesh(const std::string& name) {
  static std::map<std::string, std::unique_ptr<TiledMesh>> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return *it->second;
  auto tiled = std::make_unique<TiledMesh>();
  tiled->name = name;
  tiled->mesh = read_off_exactly(real_mesh(name));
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
