#include "codec/encoder/rd/loop_subdivide.h"

// GCC 12 reports OpenMesh's own property storage (a value-initialised VectorT pushed into a
// std::vector) as maybe-uninitialized once inlined; a false positive in library code.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>
#include <string>

#include "codec/encoder/mesh/openmesh_mesh.h"

namespace semiwave::rd {

Result<TriMesh> loop_subdivide(const TriMesh& mesh, int steps) {
  if (steps < 0 || steps > 6) {
    return Status(StatusCode::kInvalidArgument,
                  "loop_subdivide: steps must be in 0..6, got " + std::to_string(steps));
  }
  if (steps == 0) return mesh;
  for (const Triangle& t : mesh.triangles) {
    for (uint32_t v : t) {
      if (v >= mesh.positions.size()) {
        return Status(StatusCode::kInvalidMesh, "loop_subdivide: vertex index out of range");
      }
    }
  }
  OMesh om;
  if (to_openmesh(mesh, &om) != 0) {
    return Status(StatusCode::kInvalidMesh, "loop_subdivide: non-manifold faces");
  }
  OpenMesh::Subdivider::Uniform::LoopT<OMesh> loop;
  if (!loop.attach(om) || !loop(static_cast<size_t>(steps))) {
    return Status(StatusCode::kInternal, "loop_subdivide: OpenMesh's Loop subdivider failed");
  }
  loop.detach();
  return from_openmesh(om);
}

}  // namespace semiwave::rd
