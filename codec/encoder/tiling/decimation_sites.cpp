#include "codec/encoder/tiling/decimation_sites.h"

// GCC 12 reports OpenMesh's own property storage as maybe-uninitialized once inlined here; a
// false positive in library code (as in codec/encoder/rd/simplify.cpp).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include "codec/encoder/mesh/decimation_mesh.h"

namespace semiwave {

std::vector<uint32_t> decimation_survivors(const TriMesh& mesh, size_t target_vertices) {
  DecimationMesh om;
  to_openmesh(mesh, &om);  // skips faces it cannot add (non-manifold ones)
  decimate_quadric(&om, target_vertices);
  // No garbage collection: handles keep the input's indices; vertices() skips deleted ones.
  std::vector<uint32_t> survivors;
  for (const auto v : om.vertices()) {
    if (!om.is_isolated(v)) survivors.push_back(static_cast<uint32_t>(v.idx()));
  }
  return survivors;
}

}  // namespace semiwave
