// Timing of the tiling on the dev meshes, run on demand only (hidden tag):
//   SEMIWAVE_DATA_DIR=... build/tests/test_tiling "[.benchmark]"
// Prints, per mesh, the best of three runs in wall and CPU seconds; asserts nothing about speed.
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <ctime>

#include "codec/encoder/tiling/voronoi_tiling.h"
#include "tests/codec/encoder/tiling/tiling_fixture.h"

namespace semiwave {
namespace {

TEST_CASE("tiling benchmark on the dev meshes", "[.benchmark][tiling]") {
  const char* names[] = {"bunny00.off", "fandisk.off",  "elephant.off",
                         "knot1.off",   "mushroom.off", "ChineseDragon-10kv.off",
                         "bones.off",   "camel.off",    "cow.off"};
  std::printf("%-24s %8s %8s %6s %6s %9s %9s\n", "mesh", "vertices", "faces", "sites", "base",
              "wall s", "cpu s");
  for (const char* name : names) {
    const test::TiledMesh& m = test::tiled_real_mesh(name);
    double wall = 1e30, cpu = 1e30;
    size_t sites = 0, base = 0;
    for (int run = 0; run < 3; ++run) {
      const auto start = std::chrono::steady_clock::now();
      const std::clock_t cpu_start = std::clock();
      Result<Tiling> tiling = build_voronoi_tiling(m.mesh, m.adjacency, TilingOptions{});
      cpu = std::min(cpu, static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC);
      wall = std::min(
          wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      REQUIRE(tiling.is_ok());
      sites = tiling.value().sites.size();
      base = tiling.value().base_triangles.size();
    }
    std::printf("%-24s %8zu %8zu %6zu %6zu %9.3f %9.3f\n", name, m.mesh.vertex_count(),
                m.mesh.face_count(), sites, base, wall, cpu);
  }
}

}  // namespace
}  // namespace semiwave
