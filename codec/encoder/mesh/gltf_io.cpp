// glTF 2.0 reading (every triangle primitive of the scene, node transforms applied) and
// writing (one indexed primitive) with tinygltf.
#include "codec/encoder/mesh/gltf_io.h"

#include <tiny_gltf.h>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>
#include <vector>

namespace semiwave::mesh_internal {
namespace {

using Matrix = std::array<double, 16>;  // column-major, as glTF stores it

constexpr Matrix kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix c{};
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) {
      double s = 0.0;
      for (int k = 0; k < 4; ++k) s += a[4 * k + row] * b[4 * col + k];
      c[4 * col + row] = s;
    }
  }
  return c;
}

// The node's local transform: its matrix, else T * R * S.
Matrix local_transform(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    Matrix m;
    for (int i = 0; i < 16; ++i) m[i] = node.matrix[static_cast<size_t>(i)];
    return m;
  }
  Matrix m = kIdentity;
  if (node.scale.size() == 3) {
    Matrix s = kIdentity;
    for (int k = 0; k < 3; ++k) s[5 * k] = node.scale[static_cast<size_t>(k)];
    m = s;
  }
  if (node.rotation.size() == 4) {
    double x = node.rotation[0], y = node.rotation[1], z = node.rotation[2], w = node.rotation[3];
    const double norm = std::sqrt(x * x + y * y + z * z + w * w);
    if (norm > 0) {
      x /= norm, y /= norm, z /= norm, w /= norm;
    }
    const Matrix r = {1 - 2 * (y * y + z * z),
                      2 * (x * y + z * w),
                      2 * (x * z - y * w),
                      0,
                      2 * (x * y - z * w),
                      1 - 2 * (x * x + z * z),
                      2 * (y * z + x * w),
                      0,
                      2 * (x * z + y * w),
                      2 * (y * z - x * w),
                      1 - 2 * (x * x + y * y),
                      0,
                      0,
                      0,
                      0,
                      1};
    m = multiply(r, m);
  }
  if (node.translation.size() == 3) {
    Matrix t = kIdentity;
    for (int k = 0; k < 3; ++k) t[12 + k] = node.translation[static_cast<size_t>(k)];
    m = multiply(t, m);
  }
  return m;
}

Vec3 apply(const Matrix& m, const Vec3& p) {
  Vec3 q;
  for (int row = 0; row < 3; ++row) {
    q[row] = m[row] * p.x + m[4 + row] * p.y + m[8 + row] * p.z + m[12 + row];
  }
  return q;
}

class Reader {
 public:
  Reader(const tinygltf::Model& model, const std::string& path, PolygonSoup* soup,
         GltfReadInfo* info)
      : model_(model), path_(path), soup_(soup), info_(info) {}

  Status visit(int node_index, const Matrix& parent, int depth) {
    if (node_index < 0 || static_cast<size_t>(node_index) >= model_.nodes.size()) {
      return error("a scene or node refers to node " + std::to_string(node_index) + " of " +
                   std::to_string(model_.nodes.size()));
    }
    if (depth > static_cast<int>(model_.nodes.size())) {
      return error("the node hierarchy has a cycle (through node " + std::to_string(node_index) +
                   ")");
    }
    const tinygltf::Node& node = model_.nodes[static_cast<size_t>(node_index)];
    const Matrix world = multiply(parent, local_transform(node));
    if (node.mesh >= 0) {
      ++info_->nodes;
      SEMIWAVE_RETURN_IF_ERROR(read_mesh(node.mesh, world));
    }
    for (int child : node.children) SEMIWAVE_RETURN_IF_ERROR(visit(child, world, depth + 1));
    return Status::ok();
  }

  Status read_mesh(int mesh_index, const Matrix& world) {
    if (mesh_index < 0 || static_cast<size_t>(mesh_index) >= model_.meshes.size()) {
      return error("a node refers to mesh " + std::to_string(mesh_index) + " of " +
                   std::to_string(model_.meshes.size()));
    }
    const tinygltf::Mesh& mesh = model_.meshes[static_cast<size_t>(mesh_index)];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      SEMIWAVE_RETURN_IF_ERROR(
          read_primitive(mesh.primitives[p], world,
                         "mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(p)));
    }
    return Status::ok();
  }

 private:
  Status error(const std::string& what) const {
    return Status(StatusCode::kMalformedInput, "'" + path_ + "': " + what);
  }

  // Checks an accessor's bounds; on success `data` points at element 0 and `stride` is the
  // distance between elements.
  Status locate(int accessor_index, int type, const std::string& what,
                const tinygltf::Accessor** accessor, const unsigned char** data,
                size_t* stride) const {
    if (accessor_index < 0 || static_cast<size_t>(accessor_index) >= model_.accessors.size()) {
      return error(what + " refers to accessor " + std::to_string(accessor_index) + " of " +
                   std::to_string(model_.accessors.size()));
    }
    const tinygltf::Accessor& a = model_.accessors[static_cast<size_t>(accessor_index)];
    *accessor = &a;
    if (a.sparse.isSparse) return error(what + ": sparse accessors are not supported");
    if (a.type != type)
      return error(what + ": accessor " + std::to_string(accessor_index) + " has the wrong type");
    const int32_t component =
        tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
    if (component <= 0) return error(what + ": unknown component type");
    if (a.count == 0) return Status::ok();
    if (a.bufferView < 0 || static_cast<size_t>(a.bufferView) >= model_.bufferViews.size()) {
      return error(what + ": accessor " + std::to_string(accessor_index) +
                   " has no valid buffer view");
    }
    const tinygltf::BufferView& view = model_.bufferViews[static_cast<size_t>(a.bufferView)];
    if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model_.buffers.size()) {
      return error(what + ": buffer view " + std::to_string(a.bufferView) + " has no valid buffer");
    }
    const std::vector<unsigned char>& buffer =
        model_.buffers[static_cast<size_t>(view.buffer)].data;
    const int byte_stride = a.ByteStride(view);
    if (byte_stride <= 0) return error(what + ": invalid byte stride");
    const auto element =
        static_cast<uint64_t>(component) *
        static_cast<uint64_t>(tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type)));
    const uint64_t view_end = static_cast<uint64_t>(view.byteOffset) + view.byteLength;
    const uint64_t last = static_cast<uint64_t>(a.count - 1);
    if (view_end > buffer.size() || a.count > view.byteLength ||
        a.byteOffset + last * static_cast<uint64_t>(byte_stride) + element > view.byteLength) {
      return error(what + ": accessor " + std::to_string(accessor_index) + " (" +
                   std::to_string(a.count) + " elements) runs past the end of its buffer");
    }
    *data = buffer.data() + view.byteOffset + a.byteOffset;
    *stride = static_cast<size_t>(byte_stride);
    return Status::ok();
  }

  Status read_primitive(const tinygltf::Primitive& primitive, const Matrix& world,
                        const std::string& what) {
    const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN) {
      ++info_->primitives_skipped;  // points or lines: no faces
      return Status::ok();
    }
    const auto position = primitive.attributes.find("POSITION");
    if (position == primitive.attributes.end()) return error(what + " has no POSITION");
    const tinygltf::Accessor* accessor = nullptr;
    const unsigned char* data = nullptr;
    size_t stride = 0;
    SEMIWAVE_RETURN_IF_ERROR(locate(position->second, TINYGLTF_TYPE_VEC3, what + " POSITION",
                                    &accessor, &data, &stride));
    if (accessor->componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) {
      return error(what + ": POSITION is not float32 (quantized positions are not supported)");
    }
    const size_t base = soup_->positions.size();
    const size_t count = accessor->count;
    for (size_t i = 0; i < count; ++i) {
      float xyz[3];
      std::memcpy(xyz, data + i * stride, sizeof(xyz));
      soup_->positions.push_back(apply(world, {xyz[0], xyz[1], xyz[2]}));
    }

    std::vector<int64_t> corners;
    if (primitive.indices >= 0) {
      SEMIWAVE_RETURN_IF_ERROR(locate(primitive.indices, TINYGLTF_TYPE_SCALAR, what + " indices",
                                      &accessor, &data, &stride));
      corners.resize(accessor->count);
      for (size_t i = 0; i < accessor->count; ++i) {
        const unsigned char* at = data + i * stride;
        switch (accessor->componentType) {
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            corners[i] = *at;
            break;
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            uint16_t v;
            std::memcpy(&v, at, sizeof(v));
            corners[i] = v;
            break;
          }
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            uint32_t v;
            std::memcpy(&v, at, sizeof(v));
            corners[i] = v;
            break;
          }
          default:
            return error(what + ": indices must be unsigned byte, short or int");
        }
        if (corners[i] >= static_cast<int64_t>(count)) {
          return error(what + ": index " + std::to_string(i) + " refers to vertex " +
                       std::to_string(corners[i]) + " of " + std::to_string(count));
        }
      }
    } else {
      corners.resize(count);
      for (size_t i = 0; i < count; ++i) corners[i] = static_cast<int64_t>(i);
    }
    const auto add = [&](int64_t a, int64_t b, int64_t c) {
      for (int64_t v : {a, b, c}) soup_->indices.push_back(static_cast<int64_t>(base) + v);
      soup_->offsets.push_back(soup_->indices.size());
    };
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      for (size_t i = 0; i + 2 < corners.size(); i += 3)
        add(corners[i], corners[i + 1], corners[i + 2]);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      for (size_t i = 0; i + 2 < corners.size(); ++i) {
        if (i % 2 == 0) {
          add(corners[i], corners[i + 1], corners[i + 2]);
        } else {
          add(corners[i + 1], corners[i], corners[i + 2]);
        }
      }
    } else {
      for (size_t i = 1; i + 1 < corners.size(); ++i) add(corners[0], corners[i], corners[i + 1]);
    }
    ++info_->primitives;
    return Status::ok();
  }

  const tinygltf::Model& model_;
  const std::string& path_;
  PolygonSoup* soup_;
  GltfReadInfo* info_;
};

// Geometry only: images are neither decoded nor required.
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                const unsigned char*, int, void*) {
  return true;
}

}  // namespace

Result<PolygonSoup> read_soup_from_gltf(std::string_view bytes, bool binary,
                                        const std::string& path, GltfReadInfo* info) {
  GltfReadInfo local;
  GltfReadInfo& r = info != nullptr ? *info : local;
  r = GltfReadInfo{};
  if (bytes.size() > std::numeric_limits<unsigned int>::max()) {
    return Status(StatusCode::kLimitExceeded, "'" + path + "': too large for tinygltf");
  }
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_image, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  const bool ok =
      binary ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                           reinterpret_cast<const unsigned char*>(bytes.data()),
                                           static_cast<unsigned int>(bytes.size()), base_dir)
             : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(),
                                          static_cast<unsigned int>(bytes.size()), base_dir);
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
    return Status(StatusCode::kMalformedInput, "'" + path + "': tinygltf could not parse the " +
                                                   (binary ? "GLB" : "glTF") + " file" +
                                                   (err.empty() ? "" : ": " + err));
  }
  PolygonSoup soup;
  Reader reader(model, path, &soup, &r);
  std::vector<int> roots;
  if (!model.scenes.empty()) {
    const size_t scene =
        model.defaultScene >= 0 && static_cast<size_t>(model.defaultScene) < model.scenes.size()
            ? static_cast<size_t>(model.defaultScene)
            : 0;
    roots = model.scenes[scene].nodes;
  } else {
    std::vector<bool> is_child(model.nodes.size(), false);
    for (const tinygltf::Node& node : model.nodes) {
      for (int child : node.children) {
        if (child >= 0 && static_cast<size_t>(child) < is_child.size()) {
          is_child[static_cast<size_t>(child)] = true;
        }
      }
    }
    for (size_t n = 0; n < model.nodes.size(); ++n) {
      if (!is_child[n]) roots.push_back(static_cast<int>(n));
    }
    if (model.nodes.empty()) {
      // No nodes at all: every mesh once, untransformed.
      for (size_t m = 0; m < model.meshes.size(); ++m) {
        SEMIWAVE_RETURN_IF_ERROR(reader.read_mesh(static_cast<int>(m), kIdentity));
      }
    }
  }
  for (int root : roots) SEMIWAVE_RETURN_IF_ERROR(reader.visit(root, kIdentity, 0));
  return soup;
}

Result<std::string> gltf_bytes(const TriMesh& mesh, bool binary) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "semiwave";
  const size_t position_bytes = 12 * mesh.vertex_count();
  const size_t index_bytes = 12 * mesh.face_count();
  tinygltf::Buffer buffer;
  buffer.data.resize(position_bytes + index_bytes);
  std::vector<double> lo(3, std::numeric_limits<double>::infinity());
  std::vector<double> hi(3, -std::numeric_limits<double>::infinity());
  unsigned char* out = buffer.data.data();
  for (const Vec3& p : mesh.positions) {
    for (int k = 0; k < 3; ++k) {
      const auto f = static_cast<float>(p[k]);
      lo[static_cast<size_t>(k)] = std::min(lo[static_cast<size_t>(k)], static_cast<double>(f));
      hi[static_cast<size_t>(k)] = std::max(hi[static_cast<size_t>(k)], static_cast<double>(f));
      std::memcpy(out, &f, 4);
      out += 4;
    }
  }
  for (const Triangle& t : mesh.triangles) {
    for (uint32_t v : t) {
      std::memcpy(out, &v, 4);
      out += 4;
    }
  }
  model.buffers.push_back(std::move(buffer));

  tinygltf::BufferView positions_view;
  positions_view.buffer = 0;
  positions_view.byteOffset = 0;
  positions_view.byteLength = position_bytes;
  positions_view.target = TINYGLTF_TARGET_ARRAY_BUFFER;
  tinygltf::BufferView indices_view;
  indices_view.buffer = 0;
  indices_view.byteOffset = position_bytes;
  indices_view.byteLength = index_bytes;
  indices_view.target = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;
  model.bufferViews = {positions_view, indices_view};

  tinygltf::Accessor positions;
  positions.bufferView = 0;
  positions.byteOffset = 0;
  positions.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  positions.count = mesh.vertex_count();
  positions.type = TINYGLTF_TYPE_VEC3;
  if (mesh.vertex_count() > 0) {
    positions.minValues = lo;
    positions.maxValues = hi;
  }
  tinygltf::Accessor indices;
  indices.bufferView = 1;
  indices.byteOffset = 0;
  indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  indices.count = 3 * mesh.face_count();
  indices.type = TINYGLTF_TYPE_SCALAR;
  model.accessors = {positions, indices};

  tinygltf::Primitive primitive;
  primitive.attributes["POSITION"] = 0;
  primitive.indices = 1;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh gltf_mesh;
  gltf_mesh.primitives.push_back(primitive);
  model.meshes.push_back(gltf_mesh);
  tinygltf::Node node;
  node.mesh = 0;
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  std::ostringstream stream(std::ios::out | std::ios::binary);
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, stream, /*prettyPrint=*/!binary, binary)) {
    return Status(StatusCode::kInternal, "tinygltf could not serialize the mesh");
  }
  return stream.str();
}

}  // namespace semiwave::mesh_internal
