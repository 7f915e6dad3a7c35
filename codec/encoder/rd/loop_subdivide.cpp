#include "codec/encoder/rd/loop_subdivide.h"

// GCC 12 reports OpenMesh's own property storage as maybe-uninitialized once inlined (as in
// simplify.cpp); a false positive in library code.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>
#include <string>
#include <vector>

namespace semiwave::rd {
namespace {

struct DoubleTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using OMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

}  // namespace

Result<TriMesh> loop_subdivide(const TriMesh& mesh, int steps) {
  if (steps < 0 || steps > 6) {
    return Status(StatusCode::kInvalidArgument,
                  "loop_subdivide: steps must be in 0..6, got " + std::to_string(steps));
  }
  if (steps == 0) return mesh;
  OMesh om;
  std::vector<OMesh::VertexHandle> handles;
  handles.reserve(mesh.positions.size());
  for (const Vec3& p : mesh.positions)
    handles.push_back(om.add_vertex(OMesh::Point(p.x, p.y, p.z)));
  for (const Triangle& t : mesh.triangles) {
    for (uint32_t v : t) {
      if (v >= handles.size()) {
        return Status(StatusCode::kInvalidMesh, "loop_subdivide: vertex index out of range");
      }
    }
    if (!om.add_face(handles[t[0]], handles[t[1]], handles[t[2]]).is_valid()) {
      return Status(StatusCode::kInvalidMesh, "loop_subdivide: non-manifold face");
    }
  }
  OpenMesh::Subdivider::Uniform::LoopT<OMesh> loop;
  if (!loop.attach(om) || !loop(static_cast<size_t>(steps))) {
    return Status(StatusCode::kInternal, "loop_subdivide: OpenMesh's Loop subdivider failed");
  }
  loop.detach();
  TriMesh out;
  out.positions.resize(om.n_vertices());
  for (const auto v : om.vertices()) {
    const OMesh::Point& p = om.point(v);
    out.positions[static_cast<size_t>(v.idx())] = {p[0], p[1], p[2]};
  }
  out.triangles.reserve(om.n_faces());
  for (const auto f : om.faces()) {
    Triangle t{};
    int k = 0;
    for (const auto v : om.fv_range(f))
      t[static_cast<size_t>(k++)] = static_cast<uint32_t>(v.idx());
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace semiwave::rd
