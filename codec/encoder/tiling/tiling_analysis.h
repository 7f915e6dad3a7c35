// Internal to the tiling module: what the builder checks on a candidate tiling, with, for every
// failed condition, the vertices where an added site would repair it; the local repair of
// vertices where too many tiles meet; and the dual triangulation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "codec/encoder/tiling/tile_growth.h"

namespace semiwave::tiling_internal {

struct Violation {
  std::string message;
  std::vector<uint32_t> candidates;  // vertices where a new site would remove the violation
  bool on_boundary = false;          // the new site should be an input-boundary vertex
};

struct TilingAnalysis {
  std::vector<Violation> violations;  // empty: every condition holds and the dual is valid
  std::vector<Triangle> base_triangles;
  std::vector<uint32_t> corner_vertex;
};

// Where more tiles meet at a vertex than allowed (3 inside, 2 on a boundary) or a tile touches
// itself there, hands the smallest fan interval of a tile at that vertex to a neighbouring
// interval's tile (the dual's edge flip). Seed faces never move. Returns how many vertices
// changed.
int resolve_crowded_vertices(const MeshGraph& graph, FaceTiles* tiles);

TilingAnalysis analyze_tiling(const MeshGraph& graph, const std::vector<uint32_t>& sites,
                              const std::vector<uint32_t>& face_tile);

}  // namespace semiwave::tiling_internal
