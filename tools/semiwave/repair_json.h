// The RepairReport (codec/encoder/mesh/mesh_repair.h) as JSON, shared by `semiwave info` and
// `semiwave encode` (their "repairs" objects).
#pragma once

#include <nlohmann/json.hpp>

#include "codec/encoder/mesh/mesh_repair.h"

namespace semiwave::cli {

inline nlohmann::ordered_json repairs_json(const RepairReport& r) {
  return {{"changed", r.changed()},
          {"input_vertices", r.input_vertices},
          {"input_faces", r.input_faces},
          {"output_vertices", r.output_vertices},
          {"output_faces", r.output_faces},
          {"invalid_faces_dropped", r.invalid_faces_dropped},
          {"degenerate_faces_dropped", r.degenerate_faces_dropped},
          {"duplicate_vertices_welded", r.duplicate_vertices_welded},
          {"duplicate_vertices_kept", r.duplicate_vertices_kept},
          {"duplicate_faces_dropped", r.duplicate_faces_dropped},
          {"unreferenced_vertices_dropped", r.unreferenced_vertices_dropped},
          {"non_manifold_edges_split", r.non_manifold_edges_split},
          {"non_manifold_vertices_split", r.non_manifold_vertices_split},
          {"vertices_added_by_splitting", r.vertices_added_by_splitting},
          {"non_orientable_edges_cut", r.non_orientable_edges_cut},
          {"components_reoriented", r.components_reoriented},
          {"faces_flipped", r.faces_flipped},
          {"boundary_joining_edges_split", r.boundary_joining_edges_split}};
}

}  // namespace semiwave::cli
