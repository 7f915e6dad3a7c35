// read_mesh on every format variant users have (each file written here), and the glTF / GLB
// writer read back.
#include <catch2/catch.hpp>
#include <cstring>
#include <string>
#include <vector>

#include "codec/encoder/mesh/cgal_soup_reader.h"
#include "codec/encoder/mesh/format_scan.h"
#include "codec/encoder/mesh/mesh_io.h"
#include "codec/encoder/mesh/mesh_report.h"
#include "tests/support/procedural_meshes.h"
#include "tests/support/test_data.h"

namespace semiwave {
namespace {

using test::temp_dir;
using test::write_file;

TriMesh read_ok_of(const std::string& name, const std::string& contents,
                   MeshReadReport* report = nullptr) {
  const std::string path = temp_dir() + "/" + name;
  write_file(path, contents);
  Result<TriMesh> mesh = read_mesh(path, report);
  INFO(name << ": " << mesh.status().to_string());
  REQUIRE(mesh.is_ok());
  return std::move(mesh).value();
}

Status read_error_of(const std::string& name, const std::string& contents) {
  const std::string path = temp_dir() + "/" + name;
  write_file(path, contents);
  Result<TriMesh> mesh = read_mesh(path);
  REQUIRE_FALSE(mesh.is_ok());
  return mesh.status();
}

// The unit cube's corners and its 6 quads (outward), as OFF text lines.
const char* const kCubeVertices[8] = {"0 0 0", "1 0 0", "1 1 0", "0 1 0",
                                      "0 0 1", "1 0 1", "1 1 1", "0 1 1"};
const char* const kCubeQuads[6] = {"4 0 3 2 1", "4 4 5 6 7", "4 0 1 5 4",
                                   "4 2 3 7 6", "4 1 2 6 5", "4 0 4 7 3"};

void check_closed_cube(const TriMesh& m) {
  CHECK(m.vertex_count() == 8);
  CHECK(m.face_count() == 12);
  CHECK(surface_area(m) == Approx(6.0));
  const MeshReport r = compute_mesh_report(m);
  CHECK(r.genus == 0);
  CHECK(r.boundary_loops == 0);
  CHECK(validate_for_codec(r).is_ok());
}

TEST_CASE("OFF: comment header, comments between sections, blank lines", "[mesh_io][formats]") {
  std::string off =
      "# Output of a CGAL tool\n#CBP\n# polyhedral_surface 0\n# ENDCBP\n\nOFF\n8 6 0\n\n"
      "# 8 vertices\n# ------\n\n";
  for (const char* v : kCubeVertices) off += std::string(v) + "\n";
  off += "\n# 6 facets\n# ------\n\n";
  for (const char* f : kCubeQuads) off += std::string(f) + "\n\n";
  off += "\n# End of OFF #\n";
  MeshReadReport read;
  check_closed_cube(read_ok_of("commented.off", off, &read));
  CHECK(read.reader == "semiwave OFF scan");
  CHECK(read.file_faces == 6);
  CHECK(read.polygons_triangulated == 6);
  CHECK(read.double_precision);
}

TEST_CASE("OFF: COFF with vertex colours and trailing comments", "[mesh_io][formats]") {
  // As CGAL's mesh_with_colors.off: colours after x y z, '#' comments closing lines.
  std::string off = "#this is a comment\n# this is a second comment\nCOFF\n8 6 0\n\n";
  const char* colours[2] = {" 0.9 0.0 0.0 #red\n", " 0 0 0.9   #blue\n"};
  for (int v = 0; v < 8; ++v) off += std::string(kCubeVertices[v]) + colours[v % 2];
  off += "\n\n";
  for (const char* f : kCubeQuads) off += std::string(f) + "     0.9 0 0       #red\n";
  check_closed_cube(read_ok_of("colours.off", off));
}

TEST_CASE("OFF: per-face colours after the indices", "[mesh_io][formats]") {
  // quint_tris.off style (RGB floats) and integer RGBA, and a comment inside the face list.
  std::string off = "OFF\n8 6 0\n";
  for (const char* v : kCubeVertices) off += std::string(v) + "\n";
  for (int f = 0; f < 6; ++f) {
    off += std::string(kCubeQuads[f]) + (f % 2 == 0 ? " .7 0 0 \n" : " 255 0 0 255\n");
    if (f == 2) off += "# facets continue\n";
  }
  MeshReadReport read;
  check_closed_cube(read_ok_of("face_colours.off", off, &read));
  CHECK(read.file_faces == 6);
}

TEST_CASE("OFF: NOFF, CNOFF, STOFF, 4OFF and counts on the header line", "[mesh_io][formats]") {
  const std::vector<std::pair<std::string, std::string>> variants = {
      {"NOFF", " 0 0 1"}, {"CNOFF", " 0 0 1 0.5 0.5 0.5 1"}, {"STOFF", " 0.25 0.75"}};
  for (const auto& [keyword, extra] : variants) {
    INFO(keyword);
    std::string off = keyword + "\n8 6 0\n";
    for (const char* v : kCubeVertices) off += std::string(v) + extra + "\n";
    for (const char* f : kCubeQuads) off += std::string(f) + "\n";
    check_closed_cube(read_ok_of("variant.off", off));
  }
  // Homogeneous coordinates: x/w, y/w, z/w.
  std::string off = "4OFF\n8 6 0\n";
  for (const char* v : kCubeVertices) off += std::string(v) + " 0.5\n";
  for (const char* f : kCubeQuads) off += std::string(f) + "\n";
  MeshReadReport read;
  const TriMesh big = read_ok_of("homogeneous.off", off, &read);
  CHECK(read.reader == "CGAL");  // the scan does not divide by w
  CHECK(surface_area(big) == Approx(24.0));
  CHECK(big.positions[6] == Vec3{2, 2, 2});

  const TriMesh one = read_ok_of("inline.off", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  CHECK(one.face_count() == 1);
}

TEST_CASE("OFF: the scan reads the dev meshes exactly as CGAL's reader", "[mesh_io][formats]") {
  // read_mesh takes an OFF file's positions and faces from the scan (one parse, not two):
  // they must be CGAL's bit for bit, comments, CAD coordinates and boundaries included.
  for (const char* name : {"bunny00.off", "fandisk.off", "mushroom.off", "bones.off"}) {
    INFO(name);
    const std::string bytes = test::read_file(test::real_mesh(name));
    auto scan = mesh_internal::scan_off(bytes, name);
    auto cgal = mesh_internal::read_soup_with_cgal(bytes, "off", name);
    REQUIRE(scan.is_ok());
    REQUIRE(cgal.is_ok());
    REQUIRE(scan.value().complete_soup);
    const mesh_internal::PolygonSoup& ours = scan.value().faces;
    CHECK(scan.value().positions == cgal.value().positions);
    CHECK(ours.indices == cgal.value().indices);
    CHECK(ours.offsets == cgal.value().offsets);
  }
}

TEST_CASE("PLY: the scan reads binary files exactly as CGAL's reader", "[mesh_io][formats]") {
  // bunny00 as write_mesh writes it (double x y z, int lists), then as float coordinates
  // with extra properties, big-endian: read_mesh takes both from the scan.
  auto bunny = read_mesh(test::real_mesh("bunny00.off"));
  REQUIRE(bunny.is_ok());
  const std::string path = test::temp_dir() + "/bunny00.ply";
  REQUIRE(write_mesh(path, bunny.value()).is_ok());
  std::string floats = "ply\nformat binary_big_endian 1.0\nelement vertex " +
                       std::to_string(bunny.value().vertex_count()) +
                       "\nproperty float x\nproperty float y\nproperty float z\n"
                       "property uchar red\nelement face " +
                       std::to_string(bunny.value().face_count()) +
                       "\nproperty list uchar uint vertex_indices\nproperty float q\nend_header\n";
  const auto put_big = [&floats](auto value) {
    char b[sizeof(value)];
    std::memcpy(b, &value, sizeof(value));
    for (size_t i = sizeof(value); i-- > 0;) floats.push_back(b[i]);
  };
  for (const Vec3& p : bunny.value().positions) {
    for (int k = 0; k < 3; ++k) put_big(static_cast<float>(p[k]));
    put_big(uint8_t{7});
  }
  for (const Triangle& t : bunny.value().triangles) {
    put_big(uint8_t{3});
    for (uint32_t v : t) put_big(v);
    put_big(0.5f);
  }
  for (const std::string& bytes : {test::read_file(path), floats}) {
    auto scan = mesh_internal::scan_ply(bytes, "bunny00.ply");
    auto cgal = mesh_internal::read_soup_with_cgal(bytes, "ply", "bunny00.ply");
    REQUIRE(scan.is_ok());
    REQUIRE(cgal.is_ok());
    REQUIRE(scan.value().complete_soup);
    CHECK(scan.value().positions == cgal.value().positions);
    CHECK(scan.value().faces.indices == cgal.value().indices);
    CHECK(scan.value().faces.offsets == cgal.value().offsets);
  }
  MeshReadReport read;
  auto again = read_mesh(path, &read);
  REQUIRE(again.is_ok());
  CHECK(read.reader == "semiwave PLY scan");
  CHECK(again.value().positions == bunny.value().positions);
  CHECK(again.value().triangles == bunny.value().triangles);
}

TEST_CASE("OFF: binary OFF is refused as unsupported", "[mesh_io][formats]") {
  // Geomview's big-endian layout, which CGAL 5.5's soup reader misreads (colour counts).
  std::string off = "OFF BINARY\n";
  const auto put32 = [&off](uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) off += static_cast<char>(v >> shift & 0xff);
  };
  const auto put_float = [&](float f) {
    uint32_t bits;
    std::memcpy(&bits, &f, 4);
    put32(bits);
  };
  put32(4);  // vertices
  put32(4);  // faces
  put32(0);  // edges
  const float corners[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const auto& p : corners) {
    for (float c : p) put_float(c);
  }
  const uint32_t faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  for (int f = 0; f < 4; ++f) {
    put32(3);
    for (uint32_t v : faces[f]) put32(v);
    put32(f == 0 ? 3 : 0);  // colour components
    if (f == 0) {
      for (int k = 0; k < 3; ++k) put_float(0.5f);
    }
  }
  const Status s = read_error_of("binary.off", off);
  CHECK(s.code() == StatusCode::kUnsupportedFormat);
  CHECK(s.message().find("binary OFF") != std::string::npos);
}

TEST_CASE("OBJ: v/vt/vn corners, negative indices, polygons", "[mesh_io][formats]") {
  std::string obj = "# cube\nmtllib cube.mtl\no cube\n";
  for (const char* v : kCubeVertices) obj += "v " + std::string(v) + "\n";
  obj += "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\ng sides\nusemtl red\ns off\n";
  // Absolute v/vt/vn, v//vn and v/vt corners, then the same faces relative to the end.
  obj += "f 1/1/1 4/2/1 3/3/1 2/4/1\n";
  obj += "f 5//1 6//1 7//1 8//1\n";
  obj += "f 1/1 2/2 6/3 5/4\n";
  obj += "f -6/1/1 -5/2/1 -1/3/1 -2/4/1\n";  // 3 4 8 7
  obj += "f -7 -6 -2 -3\n";                  // 2 3 7 6
  obj += "f\t1\t5\t8\t4 # tabs and a comment\r\n";
  obj += "l 1 2\nvp 0.5 0.5\np 1\n";  // a polyline, a parameter-space vertex, a point
  MeshReadReport read;
  check_closed_cube(read_ok_of("cube.obj", obj, &read));
  CHECK(read.reader == "CGAL");
  CHECK(read.polygons_triangulated == 6);
}

std::string ply_header(const std::string& format, size_t vertices, size_t faces, size_t strips) {
  std::string h = "ply\nformat " + format + " 1.0\ncomment extra properties everywhere\n";
  h += "element vertex " + std::to_string(vertices) + "\n";
  h += "property float x\nproperty float y\nproperty float z\nproperty float nx\n"
       "property uchar red\nproperty float quality\n";
  h += "element face " + std::to_string(faces) + "\n";
  h += "property list uchar int vertex_indices\nproperty uchar flags\n";
  h += "element tristrips " + std::to_string(strips) + "\n";
  h += "property list int int vertex_indices\n";
  h += "element material 1\nproperty float shininess\n";
  return h + "end_header\n";
}

TEST_CASE("PLY: ASCII and binary, tristrips and extra properties", "[mesh_io][formats]") {
  // Two quads as faces, four triangles as two strips separated by -1.
  const int strip[] = {1, 2, 5, 6, -1, 3, 0, 7, 4};
  std::string ascii = ply_header("ascii", 8, 2, 1);
  for (const char* v : kCubeVertices) ascii += std::string(v) + " 0.5 200 1.5\n";
  ascii += "4 0 3 2 1 7\n4 4 5 6 7 7\n9";
  for (int v : strip) ascii += " " + std::to_string(v);
  ascii += "\n0.25\n";
  MeshReadReport read;
  const TriMesh a = read_ok_of("strips.ply", ascii, &read);
  CHECK(read.strip_triangles == 4);
  CHECK(read.file_faces == 6);
  CHECK(a.vertex_count() == 8);
  REQUIRE(a.face_count() == 4 + 4);
  CHECK(a.triangles[4] == Triangle{1, 2, 5});
  CHECK(a.triangles[5] == Triangle{5, 2, 6});  // odd strip triangles flipped
  CHECK(a.triangles[6] == Triangle{3, 0, 7});
  CHECK(a.triangles[7] == Triangle{7, 0, 4});

  std::string binary = ply_header("binary_little_endian", 8, 2, 1);
  const auto put = [&binary](const auto& value) {
    binary.append(reinterpret_cast<const char*>(&value), sizeof(value));
  };
  for (const Vec3& p : a.positions) {
    for (int k = 0; k < 3; ++k) put(static_cast<float>(p[k]));
    put(0.5f);
    put(uint8_t{200});
    put(1.5f);
  }
  for (const auto& quad : {std::vector<int>{0, 3, 2, 1}, std::vector<int>{4, 5, 6, 7}}) {
    put(uint8_t{4});
    for (int v : quad) put(int32_t{v});
    put(uint8_t{7});
  }
  put(int32_t{9});
  for (int v : strip) put(int32_t{v});
  put(0.25f);
  MeshReadReport read_binary;
  const TriMesh b = read_ok_of("strips_binary.ply", binary, &read_binary);
  CHECK(read_binary.strip_triangles == 4);
  CHECK(b.positions == a.positions);
  CHECK(b.triangles == a.triangles);

  const Status s =
      read_error_of("bad_strip.ply", ascii.substr(0, ascii.find("9 1 2")) + "3 1 2 8\n0.25\n");
  CHECK(s.code() == StatusCode::kMalformedInput);
  CHECK(s.message().find("tristrips 0") != std::string::npos);
}

TEST_CASE("PLY: 8- and 16-bit face index lists", "[mesh_io][formats]") {
  for (const std::string type : {"uchar", "ushort", "short", "uint"}) {
    INFO(type);
    std::string ply =
        "ply\nformat ascii 1.0\nelement vertex 8\nproperty double x\nproperty double y\n"
        "property double z\nelement face 6\nproperty list uchar " +
        type + " vertex_indices\nend_header\n";
    for (const char* v : kCubeVertices) ply += std::string(v) + "\n";
    for (const char* f : kCubeQuads) ply += std::string(f) + "\n";
    MeshReadReport read;
    check_closed_cube(read_ok_of("narrow.ply", ply, &read));
    CHECK(read.reader == (type == "uint" ? "CGAL" : "semiwave PLY scan"));
  }
}

TEST_CASE("PLY: tristrips alone make a closed cube", "[mesh_io][formats]") {
  // The cube as 12 triangles, written as one strip per triangle pair with restarts.
  const TriMesh cube = [] {
    TriMesh m;
    for (int i = 0; i < 8; ++i)
      m.positions.push_back({double(i & 1), double(i >> 1 & 1), double(i >> 2)});
    return m;
  }();
  // Each side a 4-vertex strip a b c d: triangles (a b c) and (c b d).
  const int sides[6][4] = {{0, 2, 1, 3}, {4, 5, 6, 7}, {0, 1, 4, 5},
                           {2, 6, 3, 7}, {1, 3, 5, 7}, {0, 4, 2, 6}};
  std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 8\nproperty double x\nproperty double y\n"
      "property double z\nelement tristrips 1\nproperty list int int vertex_indices\nend_header\n";
  for (const Vec3& p : cube.positions) {
    ply += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
  }
  ply += "29";
  for (int s = 0; s < 6; ++s) {
    for (int v : sides[s]) ply += " " + std::to_string(v);
    if (s < 5) ply += " -1";
  }
  ply += "\n";
  MeshReadReport read;
  check_closed_cube(read_ok_of("strips_only.ply", ply, &read));
  CHECK(read.strip_triangles == 12);
}

TEST_CASE("STL: ASCII and binary welded by position", "[mesh_io][formats]") {
  const TriMesh cube = test::icosphere(1);
  for (const bool binary : {false, true}) {
    INFO((binary ? "binary" : "ASCII"));
    const std::string path = temp_dir() + "/sphere.stl";
    if (binary) {
      REQUIRE(write_mesh(path, cube).is_ok());
    } else {
      std::string s = "solid sphere\n";
      char line[160];
      for (const Triangle& t : cube.triangles) {
        s += "  facet normal 0 0 0\n    outer loop\n";
        for (uint32_t v : t) {
          const Vec3& p = cube.positions[v];
          std::snprintf(line, sizeof(line), "      vertex %.17g %.17g %.17g\n", p.x, p.y, p.z);
          s += line;
        }
        s += "    endloop\n  endfacet\n";
      }
      write_file(path, s + "endsolid sphere\n");
    }
    MeshReadReport read;
    Result<TriMesh> m = read_mesh(path, &read);
    REQUIRE(m.is_ok());
    const TriMesh& back = m.value();
    CHECK(back.vertex_count() == cube.vertex_count());
    REQUIRE(back.face_count() == cube.face_count());
    for (size_t f = 0; f < cube.face_count(); ++f) {
      for (int k = 0; k < 3; ++k) {
        const Vec3& p = cube.positions[cube.triangles[f][k]];
        const Vec3& q = back.positions[back.triangles[f][k]];
        // ASCII is parsed as double, binary STL holds float32.
        for (int c = 0; c < 3; ++c) {
          CHECK(q[c] == (binary ? double(static_cast<float>(p[c])) : p[c]));
        }
      }
    }
    CHECK(read.file_vertices == 3 * cube.face_count());
    CHECK(read.duplicate_vertices_welded == 3 * cube.face_count() - cube.vertex_count());
  }
}

// A GLB built byte by byte: two primitives (indexed quad, non-indexed triangle) under a node
// hierarchy translate(10, 0, 0) -> scale(2), a triangle strip under a matrix node, and a node
// outside the scene that must not be read.
std::string two_primitive_glb() {
  std::string bin;
  const auto put = [&bin](const auto& value) {
    bin.append(reinterpret_cast<const char*>(&value), sizeof(value));
  };
  for (float v : {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}) put(v);  // 0: quad positions, 48 bytes
  for (uint16_t i : {0, 1, 2, 0, 2, 3}) put(i);                 // 48: quad indices, 12 bytes
  for (float v : {0, 0, 1, 1, 0, 1, 0, 1, 1}) put(v);           // 60: triangle, 36 bytes
  for (float v : {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}) put(v);  // 96: strip, 48 bytes
  for (uint8_t i : {0, 1, 2, 3}) put(i);                        // 144: strip indices
  const std::string json = R"({
  "asset": {"version": "2.0"},
  "scene": 0,
  "scenes": [{"nodes": [0, 3]}],
  "nodes": [{"translation": [10, 0, 0], "children": [1]}, {"scale": [2, 2, 2], "mesh": 0},
            {"mesh": 0},
            {"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1], "mesh": 1}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1},
                             {"attributes": {"POSITION": 2}, "mode": 4}]},
             {"primitives": [{"attributes": {"POSITION": 3}, "indices": 4, "mode": 5},
                             {"attributes": {"POSITION": 3}, "mode": 1}]}],
  "buffers": [{"byteLength": 148}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                  {"buffer": 0, "byteOffset": 48, "byteLength": 12},
                  {"buffer": 0, "byteOffset": 60, "byteLength": 36},
                  {"buffer": 0, "byteOffset": 96, "byteLength": 48},
                  {"buffer": 0, "byteOffset": 144, "byteLength": 4}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
     "min": [0, 0, 0], "max": [1, 1, 0]},
    {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"},
    {"bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC3",
     "min": [0, 0, 1], "max": [1, 1, 1]},
    {"bufferView": 3, "componentType": 5126, "count": 4, "type": "VEC3",
     "min": [0, 0, 0], "max": [1, 1, 0]},
    {"bufferView": 4, "componentType": 5121, "count": 4, "type": "SCALAR"}]
})";
  std::string json_chunk = json;
  while (json_chunk.size() % 4 != 0) json_chunk += ' ';
  while (bin.size() % 4 != 0) bin += '\0';
  std::string glb;
  const auto put32 = [&glb](uint32_t v) { glb.append(reinterpret_cast<const char*>(&v), 4); };
  glb += "glTF";
  put32(2);
  put32(static_cast<uint32_t>(12 + 8 + json_chunk.size() + 8 + bin.size()));
  put32(static_cast<uint32_t>(json_chunk.size()));
  glb += "JSON";
  glb += json_chunk;
  put32(static_cast<uint32_t>(bin.size()));
  glb.append("BIN\0", 4);
  glb += bin;
  return glb;
}

TEST_CASE("GLB: two primitives and node transforms", "[mesh_io][formats][gltf]") {
  MeshReadReport read;
  const TriMesh m = read_ok_of("scene.glb", two_primitive_glb(), &read);
  CHECK(read.reader == "tinygltf");
  CHECK(read.format == "glb");
  CHECK(read.gltf_nodes == 2);
  CHECK(read.gltf_primitives == 3);
  CHECK(read.gltf_primitives_skipped == 1);  // the lines primitive
  CHECK_FALSE(read.double_precision);
  REQUIRE(m.vertex_count() == 11);
  REQUIRE(m.face_count() == 5);
  // Quad under translate(10, 0, 0) * scale(2).
  CHECK(m.positions[0] == Vec3{10, 0, 0});
  CHECK(m.positions[2] == Vec3{12, 2, 0});
  CHECK(m.triangles[0] == Triangle{0, 1, 2});
  CHECK(m.triangles[1] == Triangle{0, 2, 3});
  // The non-indexed triangle, same node.
  CHECK(m.positions[4] == Vec3{10, 0, 2});
  CHECK(m.positions[6] == Vec3{10, 2, 2});
  CHECK(m.triangles[2] == Triangle{4, 5, 6});
  // The strip under the matrix node: (0 1 2), then (2 1 3) keeping the orientation.
  CHECK(m.positions[7] == Vec3{0, 0, 5});
  CHECK(m.positions[10] == Vec3{1, 1, 5});
  CHECK(m.triangles[3] == Triangle{7, 8, 9});
  CHECK(m.triangles[4] == Triangle{9, 8, 10});
  for (const Triangle& t : m.triangles) CHECK(triangle_normal_unnormalized(m, t).z > 0);
}

TEST_CASE("GLB: corrupt files are malformed input", "[mesh_io][formats][gltf]") {
  std::string glb = two_primitive_glb();
  Status s = read_error_of("cut.glb", glb.substr(0, glb.size() - 30));
  CHECK(s.code() == StatusCode::kMalformedInput);
  s = read_error_of("garbage.gltf", "{ not json");
  CHECK(s.code() == StatusCode::kMalformedInput);
  CHECK(s.message().find("tinygltf") != std::string::npos);
  // An accessor running past its buffer view.
  const size_t at = glb.find("\"count\": 6");
  REQUIRE(at != std::string::npos);
  glb.replace(at, 10, "\"count\": 9");
  s = read_error_of("overrun.glb", glb);
  CHECK(s.code() == StatusCode::kMalformedInput);
  CHECK(s.message().find("runs past the end") != std::string::npos);
}

TEST_CASE("glTF and GLB written by write_mesh read back", "[mesh_io][formats][gltf]") {
  const TriMesh mesh = test::torus(12, 7);
  for (const char* ext : {"glb", "gltf"}) {
    INFO(ext);
    const std::string path = temp_dir() + "/torus." + ext;
    REQUIRE(write_mesh(path, mesh).is_ok());
    MeshReadReport read;
    Result<TriMesh> back = read_mesh(path, &read);
    INFO(back.status().to_string());
    REQUIRE(back.is_ok());
    CHECK(read.gltf_primitives == 1);
    CHECK(back.value().triangles == mesh.triangles);
    REQUIRE(back.value().vertex_count() == mesh.vertex_count());
    for (size_t v = 0; v < mesh.vertex_count(); ++v) {
      for (int k = 0; k < 3; ++k) {
        CHECK(back.value().positions[v][k] == double(float(mesh.positions[v][k])));
      }
    }
    const std::string bytes = test::read_file(path);
    CHECK(bytes.find("semiwave") != std::string::npos);  // asset.generator
    if (std::string(ext) == "gltf") {
      CHECK(bytes.find("data:application/octet-stream;base64,") != std::string::npos);
    } else {
      CHECK(bytes.substr(0, 4) == "glTF");
    }
  }
}

TEST_CASE("files without faces are empty meshes", "[mesh_io][formats]") {
  const Status s =
      read_error_of("points.ply",
                    "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                    "property float z\nend_header\n0 0 0\n1 1 1\n");
  CHECK(s.code() == StatusCode::kInvalidMesh);
  CHECK(s.message().find("no faces") != std::string::npos);
}

}  // namespace
}  // namespace semiwave
