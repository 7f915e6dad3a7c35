#include "codec/encoder/mesh/openmesh_soup_reader.h"

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>

namespace semiwave::mesh_internal {
namespace {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;
using OpenMesh::Attributes::StatusInfo;

// Records vertices and polygons verbatim. Which virtuals OpenMesh 9's readers call (checked
// against their sources and by probing): OBJ, OFF and STL call add_vertex(Vec3f) and
// add_face(VHandles); PLY calls add_vertex() then set_point(Vec3f) (even for double
// properties). Attributes (normals, colours, texture coordinates, status) are ignored, and
// the halfedge-level calls (add_edge, add_face(HalfedgeHandle), set_next, ...) are only made
// by the OM reader, which we do not accept.
class SoupImporter final : public OpenMesh::IO::BaseImporter {
 public:
  PolygonSoup soup;

  VertexHandle add_vertex(const OpenMesh::Vec3f& p) override { return push({p[0], p[1], p[2]}); }
  VertexHandle add_vertex(const OpenMesh::Vec3d& p) override { return push({p[0], p[1], p[2]}); }
  VertexHandle add_vertex() override { return push({}); }
  void set_point(VertexHandle vh, const OpenMesh::Vec3f& p) override {
    if (vh.idx() >= 0 && static_cast<size_t>(vh.idx()) < soup.positions.size()) {
      soup.positions[static_cast<size_t>(vh.idx())] = {p[0], p[1], p[2]};
    }
  }
  FaceHandle add_face(const VHandles& corners) override {
    for (const VertexHandle& vh : corners) soup.indices.push_back(vh.idx());
    soup.offsets.push_back(soup.indices.size());
    return FaceHandle(static_cast<int>(soup.polygon_count() - 1));
  }

  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3d&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec4f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec2f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_status(VertexHandle, const StatusInfo&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec2f&) override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec3f&) override {}
  void set_status(HalfedgeHandle, const StatusInfo&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3f&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4f&) override {}
  void set_status(EdgeHandle, const StatusInfo&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3d&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4f&) override {}
  void set_status(FaceHandle, const StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}

  size_t n_vertices() const override { return soup.positions.size(); }
  size_t n_faces() const override { return soup.polygon_count(); }
  size_t n_edges() const override { return 0; }

 private:
  VertexHandle push(const Vec3& p) {
    soup.positions.push_back(p);
    return VertexHandle(static_cast<int>(soup.positions.size() - 1));
  }
};

// OpenMesh reports parse problems on its own streams; we report them as Status instead.
class QuietOpenMesh {
 public:
  QuietOpenMesh() : err_(::omerr().is_enabled()), log_(::omlog().is_enabled()) {
    ::omerr().disable();
    ::omlog().disable();
  }
  ~QuietOpenMesh() {
    if (err_) ::omerr().enable();
    if (log_) ::omlog().enable();
  }
  QuietOpenMesh(const QuietOpenMesh&) = delete;
  QuietOpenMesh& operator=(const QuietOpenMesh&) = delete;

 private:
  bool err_, log_;
};

}  // namespace

Result<PolygonSoup> read_soup_with_openmesh(const std::string& path) {
  SoupImporter importer;
  OpenMesh::IO::Options options;  // no attributes, no custom PLY properties
  bool ok = false;
  {
    const QuietOpenMesh quiet;
    ok = OpenMesh::IO::IOManager().read(path, importer, options);
  }
  if (!ok) {
    return Status(StatusCode::kMalformedInput,
                  "'" + path + "': OpenMesh's reader could not parse the file");
  }
  return std::move(importer.soup);
}

}  // namespace semiwave::mesh_internal
