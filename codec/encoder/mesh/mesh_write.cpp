// write_mesh: OBJ / OFF as ASCII at full double precision, PLY and STL binary, glTF / GLB.
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>

#include "codec/encoder/mesh/gltf_io.h"
#include "codec/encoder/mesh/mesh_io.h"

namespace semiwave {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

template <typename T>
void put(std::string* out, T value) {  // little-endian hosts only, like the readers
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out->append(bytes, sizeof(T));
}

void put_line(std::string* out, const char* format, double a, double b, double c) {
  char line[96];
  const int n = std::snprintf(line, sizeof(line), format, a, b, c);
  out->append(line, static_cast<size_t>(std::max(n, 0)));
}

void put_face(std::string* out, const char* prefix, const Triangle& t, uint32_t base) {
  *out += prefix;
  for (uint32_t v : t) {
    *out += ' ';
    *out += std::to_string(v + base);
  }
  *out += '\n';
}

std::string obj_text(const TriMesh& mesh) {
  std::string out = "# written by semiwave\n";
  for (const Vec3& p : mesh.positions) put_line(&out, "v %.17g %.17g %.17g\n", p.x, p.y, p.z);
  for (const Triangle& t : mesh.triangles) put_face(&out, "f", t, 1);
  return out;
}

std::string off_text(const TriMesh& mesh) {
  std::string out = "OFF\n" + std::to_string(mesh.vertex_count()) + " " +
                    std::to_string(mesh.face_count()) + " 0\n";
  for (const Vec3& p : mesh.positions) put_line(&out, "%.17g %.17g %.17g\n", p.x, p.y, p.z);
  for (const Triangle& t : mesh.triangles) put_face(&out, "3", t, 0);
  return out;
}

std::string ply_bytes(const TriMesh& mesh, const std::vector<std::array<uint8_t, 3>>* colors) {
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by semiwave\n";
  out += "element vertex " + std::to_string(mesh.vertex_count()) + "\n";
  out += "property double x\nproperty double y\nproperty double z\n";
  if (colors != nullptr) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "element face " + std::to_string(mesh.face_count()) + "\n";
  out += "property list uchar int vertex_indices\nend_header\n";
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    for (int k = 0; k < 3; ++k) put<double>(&out, mesh.positions[v][k]);
    if (colors != nullptr) out.append(reinterpret_cast<const char*>((*colors)[v].data()), 3);
  }
  for (const Triangle& t : mesh.triangles) {
    put<uint8_t>(&out, 3);
    for (uint32_t v : t) put<int32_t>(&out, static_cast<int32_t>(v));
  }
  return out;
}

std::string stl_bytes(const TriMesh& mesh) {
  // The header must not start with "solid", or readers may take the file for ASCII STL.
  std::string out(80, '\0');
  const char kHeader[] = "binary STL written by semiwave";
  std::memcpy(out.data(), kHeader, sizeof(kHeader) - 1);
  put<uint32_t>(&out, static_cast<uint32_t>(mesh.face_count()));
  for (const Triangle& t : mesh.triangles) {
    const Vec3 n = normalized(triangle_normal_unnormalized(mesh, t));
    for (int k = 0; k < 3; ++k) put<float>(&out, static_cast<float>(n[k]));
    for (uint32_t v : t) {
      for (int k = 0; k < 3; ++k) put<float>(&out, static_cast<float>(mesh.positions[v][k]));
    }
    put<uint16_t>(&out, 0);
  }
  return out;
}

}  // namespace

Status write_mesh(const std::string& path, const TriMesh& mesh,
                  const std::vector<std::array<uint8_t, 3>>* vertex_colors) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl" && ext != ".glb" &&
      ext != ".gltf") {
    return Status(StatusCode::kUnsupportedFormat,
                  "cannot write '" + path + "': unknown mesh format '" + ext +
                      "' (expected .obj, .off, .ply, .stl, .glb or .gltf)");
  }
  if (vertex_colors != nullptr && ext != ".ply") {
    return Status(StatusCode::kInvalidArgument,
                  "cannot write '" + path + "': vertex colours need a .ply file");
  }
  if (vertex_colors != nullptr && vertex_colors->size() != mesh.vertex_count()) {
    return Status(StatusCode::kInvalidArgument,
                  "cannot write '" + path + "': " + std::to_string(vertex_colors->size()) +
                      " colours for " + std::to_string(mesh.vertex_count()) + " vertices");
  }
  if (mesh.vertex_count() > static_cast<size_t>(INT32_MAX)) {
    return Status(StatusCode::kLimitExceeded, "cannot write '" + path + "': too many vertices");
  }
  for (size_t f = 0; f < mesh.face_count(); ++f) {
    for (uint32_t v : mesh.triangles[f]) {
      if (v >= mesh.vertex_count()) {
        return Status(StatusCode::kInvalidArgument, "cannot write '" + path + "': triangle " +
                                                        std::to_string(f) + " refers to vertex " +
                                                        std::to_string(v) + " of " +
                                                        std::to_string(mesh.vertex_count()));
      }
    }
  }
  std::string bytes;
  if (ext == ".obj") bytes = obj_text(mesh);
  if (ext == ".off") bytes = off_text(mesh);
  if (ext == ".ply") bytes = ply_bytes(mesh, vertex_colors);
  if (ext == ".stl") bytes = stl_bytes(mesh);
  if (ext == ".glb" || ext == ".gltf") {
    Result<std::string> gltf = mesh_internal::gltf_bytes(mesh, ext == ".glb");
    if (!gltf.is_ok()) return gltf.status();
    bytes = std::move(gltf).value();
  }

  const File file(std::fopen(path.c_str(), "wb"));
  if (!file) {
    return Status(StatusCode::kIoError, "cannot write '" + path + "': " + std::strerror(errno));
  }
  if (std::fwrite(bytes.data(), 1, bytes.size(), file.get()) != bytes.size() ||
      std::fflush(file.get()) != 0) {
    return Status(StatusCode::kIoError,
                  "error while writing '" + path + "': " + std::strerror(errno));
  }
  return Status::ok();
}

}  // namespace semiwave
