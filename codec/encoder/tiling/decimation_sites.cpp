#include "codec/encoder/tiling/decimation_sites.h"

// GCC 12 reports OpenMesh's own property storage as maybe-uninitialized once inlined here; a
// false positive in library code (as in codec/encoder/rd/simplify.cpp).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

namespace semiwave {
namespace {

struct DoubleTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using OMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

}  // namespace

std::vector<uint32_t> decimation_survivors(const TriMesh& mesh, size_t target_vertices) {
  OMesh om;
  std::vector<OMesh::VertexHandle> handles;
  handles.reserve(mesh.positions.size());
  for (const Vec3& p : mesh.positions)
    handles.push_back(om.add_vertex(OMesh::Point(p.x, p.y, p.z)));
  for (const Triangle& t : mesh.triangles)
    om.add_face(handles[t[0]], handles[t[1]], handles[t[2]]);  // invalid if non-manifold
  OpenMesh::Decimater::DecimaterT<OMesh> decimater(om);
  OpenMesh::Decimater::ModQuadricT<OMesh>::Handle quadric;
  decimater.add(quadric);
  decimater.module(quadric).unset_max_err();
  decimater.initialize();
  decimater.decimate_to(target_vertices);
  // No garbage collection: handles keep the input's indices; vertices() skips deleted ones.
  std::vector<uint32_t> survivors;
  for (const auto v : om.vertices()) {
    if (!om.is_isolated(v)) survivors.push_back(static_cast<uint32_t>(v.idx()));
  }
  return survivors;
}

}  // namespace semiwave
