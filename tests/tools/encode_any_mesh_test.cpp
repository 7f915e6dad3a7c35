// What the corpus sweep (tools/corpus_sweep.sh) found refused, each written by the test itself,
// encoded with the defaults, decoded, and measured against the file: the closed polyhedra,
// non-manifold vertices and edges, a mis-oriented mesh, the OFF variants, a GLB with two
// primitives and a node transform.
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "codec/encoder/mesh/mesh_io.h"
#include "tests/support/procedural_meshes.h"
#include "tests/support/test_data.h"

namespace semiwave {
namespace {

struct RoundTrip {
  nlohmann::json encode, compare;
  TriMesh decoded;
};

// encode (defaults) -> decode (finest level) -> compare against the input file.
RoundTrip round_trip(const std::string& name, const std::string& contents) {
  const std::string dir = test::temp_dir();
  const std::string in = dir + "/" + name, swv = dir + "/" + name + ".swv";
  const std::string decoded = dir + "/" + name + ".decoded.ply";
  test::write_file(in, contents);
  RoundTrip r;
  test::CommandResult c = test::run_cli({"encode", in, swv, "--json"});
  INFO(name << ": " << c.err);
  REQUIRE(c.exit_code == 0);
  r.encode = nlohmann::json::parse(c.out);
  c = test::run_cli({"decode", swv, decoded});
  INFO(c.err);
  REQUIRE(c.exit_code == 0);
  c = test::run_cli({"compare", in, decoded, "--samples", "20000", "--json"});
  INFO(c.err);
  REQUIRE(c.exit_code == 0);
  r.compare = nlohmann::json::parse(c.out);
  auto mesh = read_mesh(decoded);
  REQUIRE(mesh.is_ok());
  r.decoded = std::move(mesh.value());
  return r;
}

// The finest level has base faces x 4^J and lies on the input within Draco's and the
// quantizer's error (identity bases: the corners themselves, 10+ bits).
void check_faithful(const RoundTrip& r, double max_hausdorff = 2e-3) {
  const size_t base_faces = r.encode["base_faces"];
  const int levels = r.encode["levels"];
  CHECK(r.decoded.face_count() == base_faces << (2 * levels));
  CHECK(r.compare["hausdorff"].get<double>() <= max_hausdorff);
}

std::string path_of(const RoundTrip& r, size_t component) {
  return r.encode["base_domain"][component]["path"];
}

TEST_CASE("closed polyhedra encode as their own base mesh", "[cli][any_mesh]") {
  const std::vector<std::pair<std::string, std::string>> polyhedra = {
      {"tetrahedron.off",
       "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
       "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"},
      {"cube.off",
       "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
       "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n"},
      {"octahedron.off",
       "OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
       "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n"
       "3 0 3 5\n"},
      {"pyramid.off",
       "OFF\n5 5 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n"
       "4 0 3 2 1\n3 0 1 4\n3 1 2 4\n3 2 3 4\n3 3 0 4\n"},
  };
  for (const auto& [name, off] : polyhedra) {
    SECTION(name) {
      const RoundTrip r = round_trip(name, off);
      CHECK(path_of(r, 0) == "identity");
      check_faithful(r);
    }
  }
  SECTION("icosahedron.obj") {
    const TriMesh ico = test::icosphere(0);
    std::string obj;
    for (const Vec3& p : ico.positions) {
      obj +=
          "v " + std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
    }
    for (const Triangle& t : ico.triangles) {
      obj += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
             std::to_string(t[2] + 1) + "\n";
    }
    const RoundTrip r = round_trip("icosahedron.obj", obj);
    CHECK(r.encode["base_faces"] == 20);
    check_faithful(r);
  }
}

TEST_CASE("non-manifold vertices and edges are split, then encoded", "[cli][any_mesh]") {
  // Two tetrahedra sharing vertex 0, and a fin: a third face on the edge (1, 2).
  const std::string off =
      "OFF\n8 9 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n1 1 1\n"
      "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"
      "3 0 4 5\n3 0 5 6\n3 0 6 4\n3 4 6 5\n"
      "3 1 2 7\n";
  const RoundTrip r = round_trip("non_manifold.off", off);
  CHECK(r.encode["repairs"]["non_manifold_vertices_split"].get<int>() >= 1);
  CHECK(r.encode["repairs"]["non_manifold_edges_split"].get<int>() >= 1);
  check_faithful(r);
}

TEST_CASE("a mis-oriented mesh is oriented, then encoded", "[cli][any_mesh]") {
  TriMesh sphere = test::icosphere(3);
  for (uint32_t f = 0; f < sphere.face_count(); f += 7) {
    std::swap(sphere.triangles[f][1], sphere.triangles[f][2]);
  }
  const std::string dir = test::temp_dir();
  REQUIRE(write_mesh(dir + "/flipped.off", sphere).is_ok());
  const RoundTrip r = round_trip("flipped.off", test::read_file(dir + "/flipped.off"));
  CHECK(r.encode["repairs"]["faces_flipped"].get<size_t>() == (sphere.face_count() + 6) / 7);
  CHECK(path_of(r, 0) == "voronoi");
  check_faithful(r, 1e-2);  // a remesh of a curved surface at the default step
}

TEST_CASE("OFF variants the first sweep could not read encode", "[cli][any_mesh]") {
  const std::vector<std::pair<std::string, std::string>> variants = {
      {"comment_header.off",
       "# written by a CAD tool\n# units: mm\nOFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
       "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"},
      {"coff.off",
       "COFF\n4 4 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255 # red, green\n0 1 0 0 0 255 255\n"
       "0 0 1 9 9 9 255\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3 # last face\n"},
      {"comments_between.off",
       "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n# the faces\n\n3 0 2 1\n3 0 1 3\n"
       "# more\n3 0 3 2\n3 1 2 3\n"},
      {"face_colours.off",
       "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1 255 0 0\n3 0 1 3 0 255 0\n"
       "3 0 3 2 0 0 255\n3 1 2 3 0.5 0.5 0.5\n"},
  };
  for (const auto& [name, off] : variants) {
    SECTION(name) {
      const RoundTrip r = round_trip(name, off);
      CHECK(r.encode["input_faces"] == 4);
      check_faithful(r);
    }
  }
}

// A GLB: one mesh with two primitives (two tetrahedra), under a node scaled by 2 and
// translated by (10, 0, 0). Bytes written here, by the glTF 2.0 layout.
std::string two_primitive_glb() {
  const float positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1,   // primitive 0
                             3, 0, 0, 4, 0, 0, 3, 1, 0, 3, 0, 1};  // primitive 1
  const uint16_t indices[] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  std::string bin(reinterpret_cast<const char*>(positions), sizeof positions);
  bin.append(reinterpret_cast<const char*>(indices), sizeof indices);
  while (bin.size() % 4) bin.push_back('\0');
  nlohmann::json j;
  j["asset"] = {{"version", "2.0"}};
  j["scene"] = 0;
  j["scenes"] = {{{"nodes", {0}}}};
  j["nodes"] = {{{"mesh", 0}, {"scale", {2, 2, 2}}, {"translation", {10, 0, 0}}}};
  nlohmann::json primitives = nlohmann::json::array();
  for (int p = 0; p < 2; ++p) {
    primitives.push_back({{"attributes", {{"POSITION", 2 * p}}}, {"indices", 2 * p + 1}});
  }
  j["meshes"] = {{{"primitives", primitives}}};
  j["buffers"] = {{{"byteLength", bin.size()}}};
  j["bufferViews"] = {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 96}},
                      {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 24}}};
  nlohmann::json accessors = nlohmann::json::array();
  for (int p = 0; p < 2; ++p) {
    const double x = 3.0 * p;
    accessors.push_back({{"bufferView", 0},
                         {"byteOffset", 48 * p},
                         {"componentType", 5126},
                         {"count", 4},
                         {"type", "VEC3"},
                         {"min", {x, 0, 0}},
                         {"max", {x + 1, 1, 1}}});
    accessors.push_back({{"bufferView", 1},
                         {"byteOffset", 0},
                         {"componentType", 5123},
                         {"count", 12},
                         {"type", "SCALAR"}});
  }
  j["accessors"] = accessors;
  std::string json = j.dump();
  while (json.size() % 4) json.push_back(' ');
  auto u32 = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  const auto total = static_cast<uint32_t>(12 + 8 + json.size() + 8 + bin.size());
  return "glTF" + u32(2) + u32(total) + u32(static_cast<uint32_t>(json.size())) + "JSON" + json +
         u32(static_cast<uint32_t>(bin.size())) + std::string("BIN\0", 4) + bin;
}

TEST_CASE("a GLB with two primitives and a node transform encodes", "[cli][any_mesh][gltf]") {
  const RoundTrip r = round_trip("two_primitives.glb", two_primitive_glb());
  CHECK(r.encode["input_faces"] == 8);
  REQUIRE(r.encode["base_domain"].size() == 2);
  check_faithful(r);
  // The node's transform is in the decoded positions: x spans 2 * [0, 4] + 10.
  const BoundingBox box = bounding_box(r.decoded.positions);
  CHECK(box.min.x == Approx(10).margin(0.02));
  CHECK(box.max.x == Approx(18).margin(0.02));
  CHECK(box.max.z == Approx(2).margin(0.02));
}

}  // namespace
}  // namespace semiwave
