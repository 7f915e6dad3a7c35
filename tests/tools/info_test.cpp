// `semiwave info`: real meshes through --json, every bad-input class through exit codes and
// messages, and the help texts.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/mesh/mesh_report.h"
#include "tests/support/procedural_meshes.h"
#include "tests/support/test_data.h"

namespace semiwave {
namespace {

using test::real_mesh;
using test::run_cli;
using test::temp_dir;
using test::write_file;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

nlohmann::json info_json(const std::string& path, int expected_exit = 0) {
  const test::CommandResult r = run_cli({"info", path, "--json"});
  INFO(r.err);
  REQUIRE(r.exit_code == expected_exit);
  nlohmann::json j = nlohmann::json::parse(r.out, nullptr, /*allow_exceptions=*/false);
  REQUIRE_FALSE(j.is_discarded());
  return j;
}

std::string write_temp(const std::string& name, const std::string& contents) {
  std::string path = temp_dir() + "/" + name;
  write_file(path, contents);
  return path;
}

TEST_CASE("info --json on the bunny", "[cli][info][real]") {
  const nlohmann::json j = info_json(real_mesh("bunny00.off"));
  CHECK(j["vertices"] == 37706);
  CHECK(j["faces"] == 75408);
  CHECK(j["edges"] == 113112);
  CHECK(j["components"] == 1);
  CHECK(j["genus"] == 0);
  CHECK(j["boundary_loops"] == 0);
  CHECK(j["euler_characteristic"] == 2);
  CHECK(j["non_manifold_edges"] == 0);
  CHECK(j["non_manifold_vertices"] == 0);
  CHECK(j["degenerate_faces"] == 0);
  CHECK(j["valid"] == true);
  CHECK_FALSE(j.contains("error"));
  CHECK(j["repairs"]["changed"] == false);
  CHECK(j["repairs"]["output_vertices"] == 37706);
  CHECK(j["repairs"]["output_faces"] == 75408);
  CHECK(j["after_repair"]["valid"] == true);
  CHECK(j["after_repair"]["faces"] == 75408);
  REQUIRE(j["bbox_min"].size() == 3);
  REQUIRE(j["bbox_max"].size() == 3);
  // The JSON agrees with the library, number for number.
  const Result<TriMesh> mesh = read_mesh(real_mesh("bunny00.off"));
  REQUIRE(mesh.is_ok());
  const MeshReport r = compute_mesh_report(mesh.value());
  for (int k = 0; k < 3; ++k) {
    CHECK(j["bbox_min"][k].get<double>() == r.bbox.min[k]);
    CHECK(j["bbox_max"][k].get<double>() == r.bbox.max[k]);
  }
  CHECK(j["bbox_diagonal"].get<double>() == r.bbox_diagonal);
  CHECK(j["bbox_diagonal"].get<double>() > 0.1);
}

TEST_CASE("info --json on the other real meshes", "[cli][info][real]") {
  struct Expected {
    const char* name;
    int genus;
    int boundary_loops;  // -1: at least one
    int components;      // -1: more than one
  };
  for (const Expected& e :
       {Expected{"elephant.off", 3, 0, 1}, Expected{"knot1.off", 1, 0, 1},
        Expected{"mushroom.off", 0, 1, 1}, Expected{"ChineseDragon-10kv.off", 0, -1, 1},
        Expected{"bones.off", 0, 0, -1}, Expected{"fandisk.off", 0, 0, 1},
        Expected{"camel.off", 0, 0, 1}, Expected{"cow.off", 0, 0, 1}}) {
    INFO(e.name);
    const nlohmann::json j = info_json(real_mesh(e.name));
    CHECK(j["valid"] == true);
    CHECK(j["genus"] == e.genus);
    if (e.boundary_loops >= 0) CHECK(j["boundary_loops"] == e.boundary_loops);
    if (e.boundary_loops < 0) CHECK(j["boundary_loops"].get<int>() >= 1);
    if (e.components >= 0) CHECK(j["components"] == e.components);
    if (e.components < 0) CHECK(j["components"].get<int>() > 1);
    const int64_t chi =
        j["vertices"].get<int64_t>() - j["edges"].get<int64_t>() + j["faces"].get<int64_t>();
    CHECK(j["euler_characteristic"] == chi);
    // The library says the same.
    const Result<TriMesh> mesh = read_mesh(real_mesh(e.name));
    REQUIRE(mesh.is_ok());
    const MeshReport r = compute_mesh_report(mesh.value());
    CHECK(j["genus"] == r.genus);
    CHECK(j["boundary_loops"] == r.boundary_loops);
    CHECK(j["components"] == r.components.size());
  }
}

TEST_CASE("info on cow: a duplicate vertex is kept apart, not welded into a pinch",
          "[cli][info][real]") {
  const nlohmann::json j = info_json(real_mesh("cow.off"));
  CHECK(j["read"]["duplicate_vertices_kept"] == 1);
  CHECK(j["non_manifold_vertices"] == 0);
  CHECK(j["vertices"] == 2904);
  // Repair keeps them apart too, and changes nothing.
  CHECK(j["repairs"]["duplicate_vertices_kept"] == 1);
  CHECK(j["repairs"]["changed"] == false);
  CHECK(j["after_repair"]["vertices"] == 2904);
}

TEST_CASE("info prints an aligned human-readable report", "[cli][info][real]") {
  const test::CommandResult r = run_cli({"info", real_mesh("elephant.off")});
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.out, "genus                  3\n"));
  CHECK(contains(r.out, "vertices               2775\n"));
  CHECK(contains(r.out, "valid for the codec    yes"));
  CHECK(contains(r.out, "repair                 nothing to repair\n"));
  CHECK(contains(r.out, "after repair           valid for the codec: 2775 vertices"));
}

TEST_CASE("info on files that cannot be read", "[cli][info][errors]") {
  test::CommandResult r = run_cli({"info", temp_dir() + "/missing.off"});
  CHECK(r.exit_code == 1);
  CHECK(contains(r.err, "no such file"));

  const std::string dir = temp_dir() + "/a_directory.off";
  std::filesystem::create_directories(dir);
  r = run_cli({"info", dir});
  CHECK(r.exit_code == 1);
  CHECK(contains(r.err, "is a directory"));

  r = run_cli({"info", write_temp("mesh.abc", "OFF\n")});
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, "unknown mesh format 'abc'"));
}

TEST_CASE("info on malformed files names the problem", "[cli][info][errors]") {
  struct Case {
    const char* name;
    std::string contents;
    const char* message;
  };
  std::string garbage;
  uint32_t x = 99;
  for (int i = 0; i < 500; ++i) {
    x = x * 1664525u + 1013904223u;
    garbage += static_cast<char>(x >> 24);
  }
  const std::string ply_path = temp_dir() + "/sphere.ply";
  REQUIRE(write_mesh(ply_path, test::icosphere(1)).is_ok());
  const std::string ply = test::read_file(ply_path);
  const Case cases[] = {
      {"truncated.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
       "declares 2 faces, but the file ends after 1"},
      {"truncated.ply", ply.substr(0, ply.size() - 30), "truncated binary PLY"},
      {"garbage.ply", garbage, "not a PLY file"},
      {"garbage.stl", garbage, "not a valid STL file"},
      {"nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", "vertex 1 (line 2) has a non-finite"},
      {"inf.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n", "vertex 2 (line 3) has a non-finite"},
      {"nan.off", "OFF\n3 1 0\n0 0 nan\n1 0 0\n0 1 0\n3 0 1 2\n",
       "vertex 0 (line 3) has a non-finite"},
      {"inf.off", "OFF\n3 1 0\n0 0 0\n1 -inf 0\n0 1 0\n3 0 1 2\n",
       "vertex 1 (line 4) has a non-finite"},
      {"range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n", "refers to vertex 5"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const test::CommandResult r = run_cli({"info", write_temp(c.name, c.contents)});
    CHECK(r.exit_code == 2);
    CHECK(contains(r.err, c.message));
    CHECK(contains(r.err, "malformed_input"));
  }
}

TEST_CASE("info on meshes the codec cannot take as read: what repair changes",
          "[cli][info][errors]") {
  // Three triangles on edge (0, 1): refused as read, split by the repair (exit 0: the encoder
  // repairs its input).
  std::string path = write_temp(
      "fin.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  nlohmann::json j = info_json(path, 0);
  CHECK(j["valid"] == false);
  CHECK(j["non_manifold_edges"] == 1);
  CHECK(contains(j["error"].get<std::string>(), "edge (0, 1) has 3 faces"));
  CHECK(j["repairs"]["changed"] == true);
  CHECK(j["repairs"]["non_manifold_edges_split"] == 1);
  CHECK(j["repairs"]["non_manifold_vertices_split"] == 2);
  CHECK(j["repairs"]["vertices_added_by_splitting"] == 2);
  CHECK(j["after_repair"]["valid"] == true);
  CHECK(j["after_repair"]["vertices"] == 7);
  CHECK(j["after_repair"]["components"] == 2);
  test::CommandResult r = run_cli({"info", path});
  CHECK(r.exit_code == 0);
  CHECK(contains(r.out,
                 "valid for the codec    no: the codec needs 2-manifolds: edge (0, 1) has "
                 "3 faces"));
  CHECK(contains(r.out,
                 "repair                 1 non-manifold edges split, 2 vertices split "
                 "(+2 copies)\n"));
  CHECK(contains(r.out, "after repair           valid for the codec: 7 vertices, 3 faces"));

  // A bow tie: two triangles sharing only vertex 0.
  path = write_temp("bowtie.obj",
                    "v 0 0 0\nv 1 1 0\nv 1 -1 0\nv -1 1 0\nv -1 -1 0\nf 1 3 2\nf 1 4 5\n");
  j = info_json(path, 0);
  CHECK(j["valid"] == false);
  CHECK(j["non_manifold_vertices"] == 1);
  CHECK(j["non_manifold_edges"] == 0);
  CHECK(contains(j["error"].get<std::string>(), "the faces around vertex 0 form 2 separate fans"));
  CHECK(j["repairs"]["non_manifold_vertices_split"] == 1);
  CHECK(j["repairs"]["vertices_added_by_splitting"] == 1);
  CHECK(j["after_repair"]["valid"] == true);

  // Two triangles with opposite windings: one is flipped.
  path = write_temp("flipped.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 3 2\n");
  j = info_json(path, 0);
  CHECK(j["valid"] == false);
  CHECK(j["repairs"]["faces_flipped"] == 1);
  CHECK(j["repairs"]["components_reoriented"] == 1);
  CHECK(j["after_repair"]["valid"] == true);

  // Empty.
  r = run_cli({"info", write_temp("empty.off", "OFF\n0 0 0\n")});
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, "no faces"));
  j = info_json(write_temp("empty2.off", "OFF\n0 0 0\n"), 2);
  CHECK(j["valid"] == false);
  CHECK(contains(j["error"].get<std::string>(), "no faces"));

  // Degenerate: a zero-area triangle, and nothing left after repair.
  path = write_temp("flat.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n");
  r = run_cli({"info", path});
  CHECK(r.exit_code == 2);
  CHECK(contains(r.err, "face 0 has zero area"));
  CHECK(contains(r.err, "after repair: nothing left to encode"));
  CHECK(contains(r.out, "after repair           not valid for the codec: nothing left"));
  j = info_json(path, 2);
  CHECK(j["valid"] == false);
  CHECK(j["repairs"]["degenerate_faces_dropped"] == 1);
  CHECK(j["after_repair"]["valid"] == false);
  CHECK(contains(j["after_repair"]["error"].get<std::string>(), "all 1 faces are degenerate"));
}

TEST_CASE("info reports read clean-up: quads split, STL corners welded", "[cli][info]") {
  nlohmann::json j =
      info_json(write_temp("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"));
  CHECK(j["faces"] == 2);
  CHECK(j["read"]["polygons_triangulated"] == 1);
  CHECK(j["boundary_loops"] == 1);

  TriMesh cube;
  for (int i = 0; i < 8; ++i)
    cube.positions.push_back({double(i & 1), double(i >> 1 & 1), double(i >> 2)});
  cube.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  const std::string stl = temp_dir() + "/cube.stl";
  REQUIRE(write_mesh(stl, cube).is_ok());
  j = info_json(stl);
  CHECK(j["vertices"] == 8);
  CHECK(j["faces"] == 12);
  CHECK(j["genus"] == 0);
  CHECK(j["read"]["duplicate_vertices_welded"] == 28);
}

TEST_CASE("help and version", "[cli]") {
  test::CommandResult r = run_cli({"--help"});
  CHECK(r.exit_code == 0);
  CHECK(contains(r.out, "info"));
  CHECK(contains(r.out, "--version"));
  r = run_cli({"info", "--help"});
  CHECK(r.exit_code == 0);
  CHECK(contains(r.out, "--json"));
  CHECK(contains(r.out, "Exit status"));
  r = run_cli({"--version"});
  CHECK(r.exit_code == 0);
  CHECK(contains(r.out, "semiwave"));
  r = run_cli({"info"});
  CHECK(r.exit_code != 0);
  CHECK(contains(r.err, "FILE"));
}

}  // namespace
}  // namespace semiwave
