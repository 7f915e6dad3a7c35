// `semiwave encode` repairs its input (read_mesh_for_codec) and says what it changed.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "codec/encoder/mesh/mesh_io.h"
#include "tests/support/procedural_meshes.h"
#include "tests/support/test_data.h"

namespace semiwave {
namespace {

TEST_CASE("encode repairs a mis-oriented mesh and reports it", "[cli][encode][repair]") {
  TriMesh sphere = test::icosphere(3);
  for (uint32_t f : {7u, 100u, 901u}) std::swap(sphere.triangles[f][1], sphere.triangles[f][2]);
  const std::string in = test::temp_dir() + "/flipped_sphere.off";
  REQUIRE(write_mesh(in, sphere).is_ok());
  const std::string out = test::temp_dir() + "/flipped_sphere.swv";

  test::CommandResult r = test::run_cli({"encode", in, out, "--levels", "2", "--json"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out, nullptr, /*allow_exceptions=*/false);
  REQUIRE_FALSE(j.is_discarded());
  REQUIRE(j.contains("repairs"));
  CHECK(j["repairs"]["changed"] == true);
  CHECK(j["repairs"]["faces_flipped"] == 3);
  CHECK(j["repairs"]["components_reoriented"] == 1);
  CHECK(j["repairs"]["non_manifold_vertices_split"] == 0);
  CHECK(j["input_faces"] == sphere.face_count());

  r = test::run_cli({"encode", in, out, "--levels", "2"});
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("repaired: 3 faces flipped in 1 component\n") != std::string::npos);

  // Nothing to repair: no line.
  const std::string clean = test::temp_dir() + "/sphere.off";
  REQUIRE(write_mesh(clean, test::icosphere(3)).is_ok());
  r = test::run_cli({"encode", clean, out, "--levels", "2"});
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("repaired:") == std::string::npos);
}

}  // namespace
}  // namespace semiwave
