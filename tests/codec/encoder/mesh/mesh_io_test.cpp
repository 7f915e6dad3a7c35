// read_mesh / write_mesh: real meshes, every bad-input class, clean-up, round trips.
#include "codec/encoder/mesh/mesh_io.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>

#include "codec/common/halfedge.h"
#include "codec/encoder/mesh/mesh_report.h"
#include "tests/support/procedural_meshes.h"
#include "tests/support/test_data.h"

namespace semiwave {
namespace {

using test::real_mesh;
using test::temp_dir;
using test::write_file;

Status read_error(const std::string& path) {
  Result<TriMesh> mesh = read_mesh(path);
  REQUIRE_FALSE(mesh.is_ok());
  return mesh.status();
}

Status read_error_of(const std::string& name, const std::string& contents) {
  const std::string path = temp_dir() + "/" + name;
  write_file(path, contents);
  return read_error(path);
}

TriMesh read_ok(const std::string& path, MeshReadReport* report = nullptr) {
  Result<TriMesh> mesh = read_mesh(path, report);
  INFO(mesh.status().to_string());
  REQUIRE(mesh.is_ok());
  return std::move(mesh).value();
}

TriMesh read_ok_of(const std::string& name, const std::string& contents,
                   MeshReadReport* report = nullptr) {
  const std::string path = temp_dir() + "/" + name;
  write_file(path, contents);
  return read_ok(path, report);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

std::string ascii_stl(const TriMesh& m) {
  std::string s = "solid cube\n";
  for (const Triangle& t : m.triangles) {
    s += "facet normal 0 0 0\nouter loop\n";
    for (uint32_t v : t) {
      const Vec3& p = m.positions[v];
      s += "vertex " + std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) +
           "\n";
    }
    s += "endloop\nendfacet\n";
  }
  return s + "endsolid cube\n";
}

TEST_CASE("real meshes read with the expected size and topology", "[mesh_io][real]") {
  MeshReadReport read;
  const TriMesh bunny = read_ok(real_mesh("bunny00.off"), &read);
  CHECK(bunny.vertex_count() == 37706);
  CHECK(bunny.face_count() == 75408);
  CHECK(read.format == "off");
  CHECK(read.double_precision);
  CHECK(read.duplicate_vertices_welded == 0);
  CHECK(read.unreferenced_vertices_dropped == 0);
  const MeshReport r = compute_mesh_report(bunny);
  CHECK(r.components.size() == 1);
  CHECK(r.genus == 0);
  CHECK(r.boundary_loops == 0);
  CHECK(r.euler_characteristic == 2);
  CHECK(validate_for_codec(r).is_ok());
  // The report agrees with the halfedge structure on a manifold mesh.
  Result<HalfedgeConnectivity> he =
      HalfedgeConnectivity::build(bunny.vertex_count(), bunny.triangles);
  REQUIRE(he.is_ok());
  CHECK(he.value().edge_count() == r.edges);

  struct Expected {
    const char* name;
    int64_t genus;
    long boundary_loops;  // -1: only "at least one"
    long components;      // -1: only "more than one"
  };
  for (const Expected& e :
       {Expected{"elephant.off", 3, 0, 1}, Expected{"knot1.off", 1, 0, 1},
        Expected{"mushroom.off", 0, 1, 1}, Expected{"ChineseDragon-10kv.off", 0, -1, 1},
        Expected{"bones.off", 0, 0, -1}, Expected{"fandisk.off", 0, 0, 1},
        Expected{"camel.off", 0, 0, 1}, Expected{"cow.off", 0, 0, 1}}) {
    INFO(e.name);
    const TriMesh mesh = read_ok(real_mesh(e.name));
    const MeshReport report = compute_mesh_report(mesh);
    CHECK(report.genus == e.genus);
    if (e.boundary_loops >= 0) CHECK(report.boundary_loops == size_t(e.boundary_loops));
    if (e.boundary_loops < 0) CHECK(report.boundary_loops >= 1);
    if (e.components >= 0) CHECK(report.components.size() == size_t(e.components));
    if (e.components < 0) CHECK(report.components.size() > 1);
    CHECK(validate_for_codec(report).is_ok());
  }
}

TEST_CASE("cow's two fans meeting at one point are not welded into a pinch", "[mesh_io][real]") {
  MeshReadReport read;
  const TriMesh cow = read_ok(real_mesh("cow.off"), &read);
  CHECK(read.duplicate_vertices_kept == 1);  // vertices 44 and 2903 share a position
  CHECK(read.duplicate_vertices_welded == 0);
  CHECK(cow.vertex_count() == 2904);
  CHECK(compute_mesh_report(cow).non_manifold_vertices == 0);
}

TEST_CASE("missing and unreadable files are I/O errors", "[mesh_io][errors]") {
  const Status missing = read_error(temp_dir() + "/no_such_mesh.off");
  CHECK(missing.code() == StatusCode::kIoError);
  CHECK(contains(missing.message(), "no such file"));
  CHECK(contains(missing.message(), "no_such_mesh.off"));

  const std::string dir = temp_dir() + "/folder.off";
  std::filesystem::create_directories(dir);
  const Status directory = read_error(dir);
  CHECK(directory.code() == StatusCode::kIoError);
  CHECK(contains(directory.message(), "is a directory"));
}

TEST_CASE("unknown extensions are refused by name", "[mesh_io][errors]") {
  const Status s = read_error_of("mesh.xyz", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  CHECK(s.code() == StatusCode::kUnsupportedFormat);
  CHECK(contains(s.message(), "'xyz'"));
}

TEST_CASE("truncated files are detected, saying where", "[mesh_io][errors]") {
  Status s = read_error_of("short.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n");
  CHECK(s.code() == StatusCode::kMalformedInput);
  CHECK(contains(s.message(), "truncated OFF"));
  CHECK(contains(s.message(), "declares 2 faces, but the file ends after 1"));

  s = read_error_of("few_vertices.off", "OFF\n5 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  CHECK(s.code() == StatusCode::kMalformedInput);
  CHECK(contains(s.message(), "truncated OFF"));

  // A binary PLY cut inside the face list.
  const std::string path = temp_dir() + "/full.ply";
  REQUIRE(write_mesh(path, test::icosphere(1)).is_ok());
  const std::string bytes = test::read_file(path);
  s = read_error_of("cut.ply", bytes.substr(0, bytes.size() - 7));
  CHECK(s.code() == StatusCode::kMalformedInput);
  CHECK(contains(s.message(), "truncated binary PLY"));
  CHECK(contains(s.message(), "face 79 of 80"));

  // A binary STL cut short.
  const std::string stl_path = temp_dir() + "/full.stl";
  REQUIRE(write_mesh(stl_path, unit_cube()).is_ok());
  const std::string stl = test::read_file(stl_path);
  s = read_error_of("cut.stl", stl.substr(0, stl.size() - 20));
  CHECK(s.code() == StatusCode::kMalformedInput);
  CHECK(contains(s.message(), "declares 12 triangles (684 bytes) but the file has 664 bytes"));
}

TEST_CASE("garbage bytes under a mesh extension are malformed input", "[mesh_io][errors]") {
  std::string garbage;
  uint32_t x = 12345;
  for (int i = 0; i < 600; ++i) {
    x = x * 1103515245u + 12345u;
    garbage += static_cast<char>(x >> 24);
  }
  Status s = read_error_of("garbage.ply", garbage);
  CHECK(s.code() == StatusCode::kMalformedInput);
  CHECK(contains(s.message(), "not a PLY file"));
  s = read_error_of("garbage.stl", garbage);
  CHECK(s.code() == StatusCode::kMalformedInput);
  CHECK(contains(s.message(), "not a valid STL file"));
  s = read_error_of("garbage.off", garbage);
  CHECK(s.code() == StatusCode::kMalformedInput);
  CHECK(contains(s.message(), "not an OFF file"));
}

TEST_CASE("non-finite coordinates are refused naming the vertex", "[mesh_io][errors]") {
  for (const std::string value : {"nan", "inf", "-inf"}) {
    INFO(value);
    Status s = read_error_of("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 " + value + "\nf 1 2 3\n");
    CHECK(s.code() == StatusCode::kMalformedInput);
    CHECK(contains(s.message(), "vertex 2 (line 3) has a non-finite coordinate"));
    s = read_error_of("bad.off", "OFF\n3 1 0\n0 0 0\n" + value + " 0 0\n0 1 0\n3 0 1 2\n");
    CHECK(s.code() == StatusCode::kMalformedInput);
    CHECK(contains(s.message(), "vertex 1 (line 4) has a non-finite coordinate"));
  }
}

TEST_CASE("face indices out of range are refused naming the face", "[mesh_io][errors]") {
  Status s = read_error_of("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  CHECK(s.code() == StatusCode::kMalformedInput);
  CHECK(contains(s.message(), "face 0 (line 6) refers to vertex 3, but the file has 3 vertices"));
  s = read_error_of("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 7\n");
  CHECK(s.code() == StatusCode::kMalformedInput);
  CHECK(contains(s.message(), "face 1 (line 5) refers to vertex 6"));
  s = read_error_of("two.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n");
  CHECK(contains(s.message(), "face 0 (line 6) has 2 corners"));
}

TEST_CASE("an empty mesh is an invalid mesh", "[mesh_io][errors]") {
  Status s = read_error_of("empty.off", "OFF\n0 0 0\n");
  CHECK(s.code() == StatusCode::kInvalidMesh);
  CHECK(contains(s.message(), "no faces"));
  s = read_error_of("points.obj", "v 0 0 0\nv 1 0 0\n");
  CHECK(s.code() == StatusCode::kInvalidMesh);
}

TEST_CASE("polygons are triangulated, convex by fan and non-convex by ear clipping", "[mesh_io]") {
  MeshReadReport read;
  TriMesh quad = read_ok_of("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", &read);
  CHECK(quad.face_count() == 2);
  CHECK(read.polygons_triangulated == 1);
  CHECK(read.nonconvex_polygons == 0);
  CHECK(surface_area(quad) == Approx(1.0));

  // An L-shaped hexagon, reflex at corner 3: a fan from corner 0 would fold over.
  TriMesh ell = read_ok_of(
      "ell.off", "OFF\n6 1 0\n0 0 0\n2 0 0\n2 1 0\n1 1 0\n1 2 0\n0 2 0\n6 0 1 2 3 4 5\n", &read);
  CHECK(ell.face_count() == 4);
  CHECK(read.nonconvex_polygons == 1);
  CHECK(surface_area(ell) == Approx(3.0));
  for (const Triangle& t : ell.triangles) CHECK(triangle_normal_unnormalized(ell, t).z > 0);
}

TEST_CASE("STL's repeated corners are welded: a cube has 8 vertices", "[mesh_io]") {
  for (const bool binary : {false, true}) {
    INFO((binary ? "binary" : "ASCII"));
    const std::string path = temp_dir() + "/cube.stl";
    if (binary) {
      REQUIRE(write_mesh(path, unit_cube()).is_ok());
    } else {
      write_file(path, ascii_stl(unit_cube()));
    }
    MeshReadReport read;
    const TriMesh m = read_ok(path, &read);
    CHECK(m.vertex_count() == 8);
    CHECK(m.face_count() == 12);
    CHECK(read.file_vertices == 36);
    CHECK(read.duplicate_vertices_welded == 28);
    const MeshReport r = compute_mesh_report(m);
    CHECK(r.genus == 0);
    CHECK(r.components.size() == 1);
    CHECK(r.boundary_loops == 0);
    CHECK(validate_for_codec(r).is_ok());
  }
}

TEST_CASE("STL facets with coinciding corners are dropped, and counted", "[mesh_io]") {
  TriMesh m = unit_cube();
  m.triangles.push_back({0, 0, 1});
  const std::string path = temp_dir() + "/degenerate.stl";
  REQUIRE(write_mesh(path, m).is_ok());
  MeshReadReport read;
  const TriMesh back = read_ok(path, &read);
  CHECK(back.face_count() == 12);
  CHECK(read.file_faces == 13);
  CHECK(read.degenerate_facets_dropped == 1);
}

TEST_CASE("duplicates are welded and unreferenced vertices dropped, counting both", "[mesh_io]") {
  MeshReadReport read;
  // Two triangles of a square with the shared edge's vertices repeated, plus two unused ones.
  const TriMesh m = read_ok_of(
      "seam.off",
      "OFF\n8 2 0\n0 0 0\n1 0 0\n1 1 0\n5 5 5\n0 0 0\n1 1 0\n0 1 0\n6 6 6\n3 0 1 2\n3 4 5 6\n",
      &read);
  CHECK(read.duplicate_vertices_welded == 2);
  CHECK(read.unreferenced_vertices_dropped == 2);
  CHECK(m.vertex_count() == 4);
  CHECK(m.triangles == std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}});
  CHECK(m.positions[3] == Vec3{0, 1, 0});
  CHECK(compute_mesh_report(m).edges == 5);
}

TEST_CASE("every format round-trips through write_mesh and read_mesh", "[mesh_io]") {
  // Coordinates that need all 17 digits.
  TriMesh mesh = test::torus(12, 7);
  for (Vec3& p : mesh.positions) p = p * (1.0 / 3.0) + Vec3{1e-9, 1.0 / 7.0, -2.0 / 3.0};
  for (const char* ext : {"obj", "off", "ply"}) {
    INFO(ext);
    const std::string path = temp_dir() + "/torus." + ext;
    REQUIRE(write_mesh(path, mesh).is_ok());
    MeshReadReport read;
    const TriMesh back = read_ok(path, &read);
    CHECK(read.double_precision);
    CHECK(back.positions == mesh.positions);
    CHECK(back.triangles == mesh.triangles);
  }
  // ASCII PLY (write_mesh writes binary PLY; this is the other encoding of the same reader).
  std::string ply = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(mesh.vertex_count()) +
                    "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
                    std::to_string(mesh.face_count()) +
                    "\nproperty list uchar int vertex_indices\nend_header\n";
  char line[128];
  for (const Vec3& p : mesh.positions) {
    std::snprintf(line, sizeof(line), "%.17g %.17g %.17g\n", p.x, p.y, p.z);
    ply += line;
  }
  for (const Triangle& t : mesh.triangles) {
    ply += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
           "\n";
  }
  const TriMesh ascii = read_ok_of("torus_ascii.ply", ply);
  CHECK(ascii.positions == mesh.positions);
  CHECK(ascii.triangles == mesh.triangles);

  // STL stores float32 and no indices: same triangles, corners rounded to float.
  const std::string stl = temp_dir() + "/torus.stl";
  REQUIRE(write_mesh(stl, mesh).is_ok());
  const TriMesh back = read_ok(stl);
  REQUIRE(back.face_count() == mesh.face_count());
  CHECK(back.vertex_count() == mesh.vertex_count());
  for (size_t f = 0; f < mesh.face_count(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = mesh.positions[mesh.triangles[f][k]];
      const Vec3& q = back.positions[back.triangles[f][k]];
      CHECK(q.x == double(float(p.x)));
      CHECK(q.y == double(float(p.y)));
      CHECK(q.z == double(float(p.z)));
    }
  }
}

TEST_CASE("PLY keeps vertex colours; other formats refuse them", "[mesh_io]") {
  const TriMesh mesh = test::icosphere(1);
  std::vector<std::array<uint8_t, 3>> colors(mesh.vertex_count());
  for (size_t v = 0; v < colors.size(); ++v) colors[v] = {uint8_t(v), uint8_t(2 * v), 200};
  const std::string path = temp_dir() + "/colored.ply";
  REQUIRE(write_mesh(path, mesh, &colors).is_ok());
  const std::string bytes = test::read_file(path);
  CHECK(contains(bytes, "property uchar red"));
  const TriMesh back = read_ok(path);
  CHECK(back.positions == mesh.positions);
  CHECK(back.triangles == mesh.triangles);

  CHECK(write_mesh(temp_dir() + "/c.obj", mesh, &colors).code() == StatusCode::kInvalidArgument);
  colors.pop_back();
  CHECK(write_mesh(path, mesh, &colors).code() == StatusCode::kInvalidArgument);
  CHECK(write_mesh(temp_dir() + "/m.xyz", mesh).code() == StatusCode::kUnsupportedFormat);
  CHECK(write_mesh(temp_dir() + "/no/such/dir/m.off", mesh).code() == StatusCode::kIoError);
}

}  // namespace
}  // namespace semiwave

namespace semiwave {
namespace {

TEST_CASE("mutated files never crash and never yield out-of-range data", "[mesh_io][robust]") {
  const TriMesh mesh = test::icosphere(1);
  uint64_t x = 88172645463325252ull;  // xorshift: the same mutations every run
  const auto next = [&x]() {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    return x;
  };
  for (const std::string ext : {"obj", "off", "ply", "stl", "glb", "gltf"}) {
    INFO(ext);
    const std::string source = temp_dir() + "/source." + ext;
    REQUIRE(write_mesh(source, mesh).is_ok());
    const std::string original = test::read_file(source);
    size_t accepted = 0;
    for (int i = 0; i < 150; ++i) {
      std::string bytes = original;
      for (uint64_t k = 0, n = 1 + next() % 6; k < n && !bytes.empty(); ++k) {
        const size_t pos = next() % bytes.size();
        switch (next() % 4) {
          case 0:
            bytes[pos] = static_cast<char>(next());
            break;
          case 1:
            bytes.erase(pos, 1 + next() % 16);
            break;
          case 2:
            bytes.insert(pos, 1, " 0123456789-.naif\n"[next() % 18]);
            break;
          default:
            bytes.resize(pos);
            break;
        }
      }
      const std::string path = temp_dir() + "/mutated." + ext;
      write_file(path, bytes);
      const Result<TriMesh> read = read_mesh(path);
      if (!read.is_ok()) {
        CHECK_FALSE(read.status().message().empty());
        continue;
      }
      ++accepted;
      const TriMesh& m = read.value();
      REQUIRE_FALSE(m.triangles.empty());
      for (const Vec3& p : m.positions) REQUIRE(is_finite(p));
      for (const Triangle& t : m.triangles) {
        for (uint32_t v : t) REQUIRE(v < m.vertex_count());
      }
    }
    CHECK(accepted < 150);  // the mutations do break files
  }
}

}  // namespace
}  // namespace semiwave
