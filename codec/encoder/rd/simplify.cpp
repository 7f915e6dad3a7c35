#include "codec/encoder/rd/simplify.h"

// GCC 12 reports OpenMesh's own property storage (a value-initialised VectorT pushed into a
// std::vector) as maybe-uninitialized once inlined; a false positive in library code.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <meshoptimizer.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "codec/encoder/mesh/decimation_mesh.h"

namespace semiwave::rd {
namespace {

// Keeps only referenced vertices, in their first-index order of `positions`.
TriMesh compact(const std::vector<Vec3>& positions, const std::vector<Triangle>& triangles) {
  constexpr uint32_t kUnused = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> remap(positions.size(), kUnused);
  for (const Triangle& t : triangles) {
    for (uint32_t v : t) remap[v] = 0;
  }
  TriMesh out;
  for (size_t v = 0; v < positions.size(); ++v) {
    if (remap[v] == kUnused) continue;
    remap[v] = static_cast<uint32_t>(out.positions.size());
    out.positions.push_back(positions[v]);
  }
  out.triangles.reserve(triangles.size());
  for (const Triangle& t : triangles)
    out.triangles.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
  return out;
}

TriMesh simplify_meshopt(const TriMesh& mesh, size_t target_vertices) {
  std::vector<float> xyz;
  xyz.reserve(3 * mesh.positions.size());
  for (const Vec3& p : mesh.positions) {
    xyz.push_back(static_cast<float>(p.x));
    xyz.push_back(static_cast<float>(p.y));
    xyz.push_back(static_cast<float>(p.z));
  }
  std::vector<unsigned int> indices;
  indices.reserve(3 * mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) indices.insert(indices.end(), t.begin(), t.end());
  // A closed manifold has about twice as many faces as vertices: aim at the matching index
  // count, then refine once on the vertex count actually reached.
  const double faces_per_vertex =
      static_cast<double>(mesh.triangles.size()) / static_cast<double>(mesh.positions.size());
  std::vector<unsigned int> out(indices.size());
  TriMesh result;
  double target_faces = faces_per_vertex * static_cast<double>(target_vertices);
  for (int attempt = 0; attempt < 3; ++attempt) {
    const auto target_indices = 3 * static_cast<size_t>(target_faces);
    const size_t n = meshopt_simplify(out.data(), indices.data(), indices.size(), xyz.data(),
                                      mesh.positions.size(), 3 * sizeof(float), target_indices,
                                      /*target_error=*/1.0f, /*options=*/0, nullptr);
    std::vector<Triangle> triangles(n / 3);
    for (size_t f = 0; f < n / 3; ++f) triangles[f] = {out[3 * f], out[3 * f + 1], out[3 * f + 2]};
    result = compact(mesh.positions, triangles);
    const double reached = static_cast<double>(result.positions.size());
    const double wanted = static_cast<double>(target_vertices);
    if (reached == 0 || std::abs(reached - wanted) <= 0.02 * wanted) break;
    target_faces *= wanted / reached;
  }
  return result;
}

TriMesh simplify_openmesh(const TriMesh& mesh, size_t target_vertices) {
  DecimationMesh om;
  to_openmesh(mesh, &om);  // skips faces it cannot add (non-manifold ones)
  decimate_quadric(&om, target_vertices);
  om.garbage_collection();
  const TriMesh decimated = from_openmesh(om);
  return compact(decimated.positions, decimated.triangles);
}

Status check_mesh(const TriMesh& mesh) {
  if (mesh.triangles.empty() || mesh.positions.empty()) {
    return Status(StatusCode::kInvalidMesh, "simplify: empty mesh");
  }
  for (const Triangle& t : mesh.triangles) {
    for (uint32_t v : t) {
      if (v >= mesh.positions.size()) {
        return Status(StatusCode::kInvalidMesh, "simplify: vertex index out of range");
      }
    }
  }
  return Status::ok();
}

}  // namespace

const char* simplifier_name(Simplifier s) {
  return s == Simplifier::kMeshoptimizer ? "meshopt" : "openmesh";
}

Result<TriMesh> simplify_keeping(const TriMesh& mesh, const std::vector<uint32_t>& keep) {
  SEMIWAVE_RETURN_IF_ERROR(check_mesh(mesh));
  std::vector<uint8_t> kept(mesh.positions.size(), 0);
  size_t distinct = 0;
  for (uint32_t v : keep) {
    if (v >= mesh.positions.size()) {
      return Status(StatusCode::kInvalidArgument, "simplify_keeping: vertex index out of range");
    }
    distinct += kept[v] == 0;
    kept[v] = 1;
  }
  if (distinct < 4) {
    return Status(StatusCode::kInvalidArgument, "simplify_keeping: fewer than 4 vertices to keep");
  }
  DecimationMesh om;
  to_openmesh(mesh, &om);  // skips faces it cannot add (non-manifold ones)
  om.request_vertex_status();
  for (const auto v : om.vertices()) {
    if (kept[static_cast<size_t>(v.idx())]) om.status(v).set_locked(true);
  }
  decimate_quadric(&om, distinct);
  om.garbage_collection();
  om.release_vertex_status();
  const TriMesh decimated = from_openmesh(om);
  return compact(decimated.positions, decimated.triangles);
}

Result<TriMesh> simplify(const TriMesh& mesh, size_t target_vertices, Simplifier simplifier) {
  if (target_vertices < 4) {
    return Status(
        StatusCode::kInvalidArgument,
        "simplify: target vertex count must be at least 4, got " + std::to_string(target_vertices));
  }
  SEMIWAVE_RETURN_IF_ERROR(check_mesh(mesh));
  if (target_vertices >= mesh.positions.size()) return compact(mesh.positions, mesh.triangles);
  return simplifier == Simplifier::kMeshoptimizer ? simplify_meshopt(mesh, target_vertices)
                                                  : simplify_openmesh(mesh, target_vertices);
}

}  // namespace semiwave::rd
