// TriMesh <-> OpenMesh's triangle mesh (double positions), and OpenMesh's quadric decimation,
// for the code that runs OpenMesh's algorithms (the tiling's decimation sites, the rd tools'
// simplify + Draco and Loop subdivision). Include from .cpp files of modules that link
// OpenMeshCore and OpenMeshTools only, after silencing GCC 12's maybe-uninitialized false
// positive in OpenMesh (as simplify.cpp does).
#pragma once

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <cstddef>
#include <vector>

#include "codec/common/tri_mesh.h"

namespace semiwave {

struct OpenMeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using OMesh = OpenMesh::TriMesh_ArrayKernelT<OpenMeshTraits>;

// Adds `mesh` to the empty `om`; returns the faces OpenMesh could not add (non-manifold ones).
// Precondition: every index < mesh.positions.size().
inline size_t to_openmesh(const TriMesh& mesh, OMesh* om) {
  std::vector<OMesh::VertexHandle> handles;
  handles.reserve(mesh.positions.size());
  for (const Vec3& p : mesh.positions)
    handles.push_back(om->add_vertex(OMesh::Point(p.x, p.y, p.z)));
  size_t refused = 0;
  for (const Triangle& t : mesh.triangles) {
    refused += !om->add_face(handles[t[0]], handles[t[1]], handles[t[2]]).is_valid();
  }
  return refused;
}

// `om` (garbage-collected) as a TriMesh, OpenMesh's vertex and face order.
inline TriMesh from_openmesh(const OMesh& om) {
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

// Quadric-decimates `om` (halfedge collapses ordered by Garland-Heckbert error, no error bound:
// OpenMesh's DecimaterT with ModQuadricT) until `target_vertices` remain or no collapse is legal.
// Deleted elements stay marked: their status is requested here and outlives the decimater
// (whose destructor releases its own request), so `om.vertices()` skips them and
// `om.garbage_collection()` removes them; until then handles keep their input indices.
// Mesh: OMesh or a type derived from it (the decimater calls Mesh's is_collapse_ok).
template <class Mesh>
void decimate_quadric(Mesh* om, size_t target_vertices) {
  om->request_vertex_status();
  om->request_edge_status();
  om->request_face_status();
  OpenMesh::Decimater::DecimaterT<Mesh> decimater(*om);
  typename OpenMesh::Decimater::ModQuadricT<Mesh>::Handle quadric;
  decimater.add(quadric);
  decimater.module(quadric).unset_max_err();
  decimater.initialize();
  decimater.decimate_to(target_vertices);
}

}  // namespace semiwave
