#include "codec/encoder/param/disc_topology.h"

namespace semiwave::param {

PatchTopology patch_topology(const HalfedgeConnectivity& adjacency) {
  PatchTopology t;
  uint32_t components = 0;
  adjacency.face_components(&components);
  t.components = components;
  t.boundary_loops = adjacency.boundary_loops().size();
  long referenced = 0;
  for (uint32_t v = 0; v < adjacency.vertex_count(); ++v) {
    if (adjacency.outgoing(v) == HalfedgeConnectivity::kInvalid) {
      ++t.isolated_vertices;
    } else {
      ++referenced;
    }
  }
  t.euler_characteristic = referenced - static_cast<long>(adjacency.edge_count()) +
                           static_cast<long>(adjacency.face_count());
  t.genus = (2 - t.euler_characteristic - static_cast<long>(t.boundary_loops)) / 2;
  return t;
}

std::string describe_topology(const PatchTopology& t) {
  if (t.components == 0) return "empty (no triangles)";
  std::string s;
  if (t.components > 1) return std::to_string(t.components) + " connected components";
  if (t.boundary_loops == 0) {
    s = "closed surface (genus " + std::to_string(t.genus) + ")";
  } else if (t.boundary_loops > 1) {
    s = std::to_string(t.boundary_loops) + " boundary loops";
    if (t.genus > 0) s += " and genus " + std::to_string(t.genus);
  } else if (t.genus != 0) {
    s = "1 boundary loop with " + std::to_string(t.genus) + " handle" + (t.genus == 1 ? "" : "s") +
        " (genus " + std::to_string(t.genus) + ")";
  } else {
    s = "disc";
  }
  if (t.isolated_vertices > 0) {
    s += (s == "disc" ? " with " : ", ") + std::to_string(t.isolated_vertices) +
         " isolated vertices";
  }
  return s;
}

Status check_disc(const HalfedgeConnectivity& adjacency) {
  const PatchTopology t = patch_topology(adjacency);
  if (t.components == 1 && t.boundary_loops == 1 && t.genus == 0 && t.isolated_vertices == 0) {
    return Status::ok();
  }
  return Status(StatusCode::kInvalidMesh, "patch is not a disc: " + describe_topology(t));
}

}  // namespace semiwave::param
