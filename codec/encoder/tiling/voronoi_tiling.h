// Voronoi tiling of a triangle mesh and its dual base triangulation (Eck et al. 1995, as
// refined by the seed paper, section 4).
//
// Tiles are sets of input FACES grown by multi-source Dijkstra from sites (input vertices), so
// tile boundaries are chains of input edges and tile corners (Voronoi vertices) are input
// vertices. Sites are placed by geodesic farthest-point sampling (optionally after sites where
// quadric decimation keeps vertices: TilingOptions::decimation_spacing), relaxed toward the
// centres of their tiles, then more sites are added (and degenerate corners resolved locally) until
// every condition below holds and the dual is a valid triangulation with the input's topology; a
// component that cannot be repaired starts again from other sites. Sliver tiles the repair left
// lose their site when the conditions still hold without it.
//
// Sharp features: interior vertices where three or more creases meet (normals of the two faces
// of an edge more than 60 degrees apart; CAD corners such as fandisk's) become sites first, when
// they are half a site spacing apart, and relaxation leaves them there, so the base mesh keeps
// those corners exactly. Tile boundaries do not follow creases.
//
// Beyond the conditions, the builder guarantees: a tile with no input boundary edge has its site
// at an interior vertex of the tile (all the vertex's faces in the tile) whenever the tile has
// such a vertex (only slivers of a few faces on very coarse meshes have none); the result is a
// deterministic function of the mesh and the options.
//
// Conditions on the final tiling (what check_eck_conditions verifies, in this order):
//  (0) every face has a tile; tile t's site sites[t] is a vertex of at least one face of tile t;
//      sites are distinct.
//  (1) every tile is a topological disc: its faces are connected through shared edges, at every
//      vertex its faces form ONE interval of the vertex's fan (no self-touching), and its Euler
//      characteristic V - E + F is 1.
//  (2) two tiles share at most one connected chain of edges, and that chain is not closed (it
//      has two distinct end vertices).
//  (3) at most three tiles meet at an interior input vertex; at most two at a boundary vertex.
//  (4) input boundaries: a tile that has an input boundary edge has all of its boundary edges in
//      ONE connected chain, and its site lies on that chain. The points where two tiles meet on
//      an input boundary are Voronoi vertices of valence 2 (two tiles + the outside) and give
//      no base triangle. A chain between two tiles never has both ends on an input boundary.
//      Every input boundary loop meets at least 3 tiles.
//  (5) a tile with no input boundary edge has at least 3 neighbouring tiles.
//  (6) base_triangles / corner_vertex are exactly the interior vertices where 3 tiles meet, each
//      with its tiles in counter-clockwise order around that vertex.
// Then the base triangles over the sites form an oriented 2-manifold with the input's genus,
// boundary-loop count and component count (the builder verifies this too and adds sites where
// it fails); each input boundary loop becomes a loop of base boundary edges between consecutive
// boundary sites.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "codec/common/halfedge.h"
#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"

namespace semiwave {

struct Tiling {
  // Per tile: the input vertex that is its site (a base vertex).
  std::vector<uint32_t> sites;
  // Per input face: its tile.
  std::vector<uint32_t> face_tile;
  // Per Voronoi vertex (3 tiles meet): the 3 tiles, ccw like the input.
  std::vector<Triangle> base_triangles;
  // Per base triangle: the input vertex where its 3 tiles meet.
  std::vector<uint32_t> corner_vertex;
};

struct TilingOptions {
  // Wanted number of base triangles. 0 = automatic: min(250, input faces / 40), i.e. the seed
  // paper's ~250 for a bunny-sized scan and ~80 input faces per tile for small meshes (never
  // fewer than 20 faces per tile at placement). The conditions force sites of their own (thin
  // limbs, handles, holes, 4 per component); when they overshoot the target by more than 25%
  // the builder places fewer and keeps the nearer result, but a mesh has a floor (camel: ~220
  // base faces whatever the target; bunny00: 100 -> 124, 400 -> 400).
  int target_base_faces = 0;
  int relaxation_rounds = 3;  // Lloyd-like moves of each site toward the centre of its tile
  uint32_t seed = 1;          // picks the first site of each component (deterministic per seed)
  // > 0: after boundary sites and feature corners, sites at the vertices that quadric
  // decimation to the site count keeps (decimation_sites.h), each one taken when it is at
  // least decimation_spacing times the site spacing from the sites so far; relaxation leaves
  // them in place; farthest-point sampling places the rest. 0: farthest-point sampling alone.
  // Meshes of more than 2^17 faces always take farthest-point sampling (the decimation would
  // cost more than the rest of the tiling several times over).
  double decimation_spacing = 0;
};

// Builds the tiling and its dual.
// Preconditions: `adjacency` was built from mesh.triangles (so the input is an oriented
// 2-manifold, possibly with boundary: HalfedgeConnectivity::build refuses non-manifold input);
// positions are finite. Unreferenced vertices are ignored. Several components are tiled
// independently (one base component each).
// Errors: kInvalidMesh for an empty mesh, non-finite positions, a component too small to tile
// ("component N has only K faces ..."), a bounded component without an interior vertex, or two
// boundary loops joined by an interior edge (the tile holding that edge would touch both loops,
// which no dual triangulation allows: separate_boundary_loops.h splits such edges);
// kInvalidArgument for a negative target or relaxation count or an adjacency of another mesh;
// kLimitExceeded when a component still violates the conditions after a bounded number of repair
// rounds and fresh starts (very coarse components, e.g. an icosahedron, or strips two faces wide):
// never an endless loop. Cost: a few face-Dijkstra passes per repair round, O(F log F) each; about
// 0.1-0.2 s of CPU for the 75k-face bunny.
Result<Tiling> build_voronoi_tiling(const TriMesh& mesh, const HalfedgeConnectivity& adjacency,
                                    const TilingOptions& options);

// Adds one site inside each of `regions` (each a set of input vertices, e.g. the vertices that
// map into a badly stretched base face) to an existing tiling and repairs it: the site goes to
// the region's vertex farthest (geodesically) from every site so far, among those that can take
// a site (interior sites off the boundary strip and not next to another site; boundary sites on
// the boundary; a region with no such vertex adds none). The old sites stay where they are (no
// relaxation), so the tiles away from the regions keep their shape; then the repair rounds,
// pruning of slivers (never of a new site) and moving sites inside run as in
// build_voronoi_tiling. When no region adds a site the tiling comes back as it was. This is Eck's
// site insertion driven by a criterion of the caller's (base_domain.h's fidelity rounds).
// Preconditions: as build_voronoi_tiling; `tiling` is a valid tiling of this mesh (e.g. its
// result); region vertices are < mesh.vertex_count() (others are ignored).
// Errors: those of build_voronoi_tiling (kLimitExceeded when the repair fails: the caller keeps
// the old tiling).
Result<Tiling> refine_voronoi_tiling(const TriMesh& mesh, const HalfedgeConnectivity& adjacency,
                                     const Tiling& tiling,
                                     const std::vector<std::vector<uint32_t>>& regions,
                                     const TilingOptions& options);

// Independent check of conditions (0)-(6) above on any tiling (it shares no bookkeeping with the
// builder). Returns ok or the first violation found, naming the tiles / vertices involved.
Status check_eck_conditions(const TriMesh& mesh, const HalfedgeConnectivity& adjacency,
                            const Tiling& tiling);

// Tile of every input vertex: the tile of its faces when they agree, else the tile whose site is
// nearest among those of its faces (tile-boundary vertices); kInvalid for unreferenced vertices.
std::vector<uint32_t> vertex_tiles(const TriMesh& mesh, const HalfedgeConnectivity& adjacency,
                                   const Tiling& tiling);

// A distinct, deterministic RGB colour per tile (neighbouring tiles get different hues most of
// the time), for debugging output such as coloured PLY files.
std::vector<std::array<uint8_t, 3>> tile_colors(const Tiling& tiling);

}  // namespace semiwave
