// The base domain: a coarse triangulation of the input (one base vertex per Voronoi site) and a
// continuous, bijective parameterization of the input over it (Eck et al. 1995, as refined by
// the seed paper). Stages: Voronoi tiling (codec/encoder/tiling), initial base-edge curves
// (straight segments from each site to the middle of each shared tile-boundary chain, drawn in a
// circle parameterization of the tile), edge straightening (each interior base edge redrawn as
// the diagonal of a planar quadrilateral parameterization of its two faces' regions), then each
// base face's region mapped onto the canonical triangle.
//
// Canonical triangle of base face f: corner k = base.triangles[f][k] at c0 = (0,0), c1 = (1,0),
// c2 = (0,1); a point has barycentric coordinates (1 - u - v, u, v).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "codec/common/domain_point.h"
#include "codec/common/halfedge.h"
#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"
#include "codec/common/vec3.h"
#include "codec/encoder/parallel/parallel_for.h"
#include "codec/encoder/param/parameterize.h"
#include "codec/encoder/tiling/voronoi_tiling.h"

namespace semiwave {

// The input surface inside one base face, overlaid (cut) along its three curves.
struct Chart {
  std::vector<Vec2> uv;             // planar triangulation exactly covering the canonical triangle
  std::vector<Vec3> xyz;            // the point of the input surface at each chart vertex
  std::vector<Triangle> triangles;  // ccw in uv, bijective (no flips)
};

// How the base domain of one connected component of the input was built
// (component_domains.h). On-disk nothing depends on it; --json reports it.
enum class DomainPath {
  kVoronoi,         // the seed's Voronoi tiling on the component as it is
  kVoronoiRefined,  // the same on the component split 1-to-4 (`refinements` times)
  kIdentity,        // the component is its own base mesh (identity parameterization)
};
const char* domain_path_name(DomainPath path);  // "voronoi", "voronoi-refined", "identity"

struct ComponentDomain {
  size_t input_faces = 0, input_vertices = 0;
  DomainPath path = DomainPath::kVoronoi;
  int refinements = 0;  // 1-to-4 splits before the tiling (kVoronoiRefined)
  size_t base_vertices = 0, base_faces = 0;
  std::string fallback_reason;  // why the paths before this one failed (empty for kVoronoi)
};

// site_vertex value of a base vertex that is no input vertex (a midpoint of a refined component).
inline constexpr uint32_t kNoInputVertex = 0xffffffffu;

struct BaseDomain {
  TriMesh base;  // sites (positions of input vertices), ccw like the input
  // Input vertex of each base vertex: the tiling's site, except that a site on its tile's boundary
  // (away from the input boundary) moves to an interior vertex of the tile, where the tile's
  // curves can meet (stats.moved_sites).
  std::vector<uint32_t> site_vertex;
  // One per base face. Boundary vertices on a shared base edge have the same xyz on both sides
  // and matching (mirrored) parameters: both sides space them by the same chord lengths.
  std::vector<Chart> charts;
  std::vector<DomainPoint> vertex_map;  // every input vertex: a base face and its (u, v) there
  std::vector<uint32_t> vertex_tile;    // Voronoi tile of every input vertex (--patches colouring)
  // Per connected component of the input (ordered by first face): the path its domain took.
  // Filled by build_base_domain_for_any_mesh (component_domains.h); build_base_domain leaves it
  // empty.
  std::vector<ComponentDomain> components;
  struct Seconds {
    double tiling = 0, straightening = 0, parameterization = 0;
    double curves = 0;  // extension: initial curves (cutting the tiles), not in the three above
  } seconds;
  // Extensions: how the build went.
  struct Stats {
    size_t cut_vertices = 0;           // vertices of the final overlay (input + curve crossings)
    size_t moved_sites = 0;            // sites on their tile's boundary moved inside the tile
    size_t straightened_edges = 0;     // interior base edges redrawn by straightening
    size_t straightening_skipped = 0;  // interior base edges left as they were (degenerate diamond)
    size_t param_fallbacks = 0;        // patch maps re-solved (direct solver / mean-value weights)
                                       // because the first solve flipped a triangle
    size_t flipped_edges = 0;          // interior base edges flipped to fit the surface
    size_t flips_skipped = 0;          // flips wanted whose diagonal could not be drawn
    size_t fidelity_rounds = 0;        // fidelity rounds that changed the domain
    size_t fidelity_sites = 0;         // sites they added (net of pruning)
  } stats;
};

// Fidelity rounds (build_base_domain): after the domain is built, every chart whose map
// stretches the surface beyond max_stretch (ChartStretch::l2, chart_stretch.h: 1 = isometric) or
// holds more than max_area_share times the mean chart area (a remesh samples every chart
// alike, so a large chart is sampled coarsely) gets a site (refine_voronoi_tiling: at its input
// vertex farthest from every site, e.g. the tip of a limb squeezed into a chart), and the domain
// is built again; at most `rounds` times. The rounds ask for at most max_added_sites times the
// first tiling's sites in all, worst charts first when that budget runs out (the tiling's repair
// may add a few sites of its own to keep Eck's conditions).
// Before any round, decimation_spacing > 0 places the first tiling's sites where quadric
// decimation keeps vertices (TilingOptions::decimation_spacing; it overrides tiling's value).
// The limits below are the encoder's (stream::default_fidelity, where they are measured).
struct FidelityOptions {
  int rounds = 0;  // 0: the seed's domain as it is
  double max_stretch = 2;
  double max_area_share = 2;
  double max_added_sites = 1;
  double decimation_spacing = 0;  // 0: the tiling's own (farthest-point sampling by default)
  // > 0: after straightening, an interior base edge whose other diagonal lets the two flat
  // base triangles fit the surface with less than flip_ratio times the squared distance
  // (diamond_fit.h), by at least flip_least_gain times the mean diamond's, is flipped (a
  // data-dependent base triangulation; 0: the tiling's dual).
  double flip_ratio = 0;
  double flip_least_gain = 1;
  // Rounds of fits and flips per domain build, until a round flips nothing: each straightens
  // the flipped diamonds' neighbours again, and the next fits the diamonds that changed.
  int flip_passes = 1;
};

struct BaseDomainOptions {
  int target_base_faces = 0;  // 0: tiling.target_base_faces (itself 0 = automatic)
  param::Weights weights = param::Weights::kShapePreserving;  // for every patch map
  int straightening_passes = 1;                               // 0 keeps the initial curves
  TilingOptions tiling;
  FidelityOptions fidelity;
  // Threads for the tiles' and charts' maps (the domain does not depend on the count) and
  // progress within the stage.
  parallel::Options parallel;
};

// Builds the base domain of `input`.
// Preconditions: none beyond a readable mesh; the input is validated here.
// Errors: kInvalidMesh when the input is not an oriented 2-manifold (HalfedgeConnectivity::build's
// message), is empty, or is too small to tile (the tiling's message); kInvalidArgument for
// negative options; kInternal when a stage breaks an invariant it should guarantee (names it).
// Input vertices used by no face are mapped to face 0, (0, 0).
Result<BaseDomain> build_base_domain(const TriMesh& input, const BaseDomainOptions& options = {});

// The input checks every base-domain builder starts with: at least one triangle, finite
// positions, an oriented 2-manifold (kInvalidMesh naming the problem). Returns its adjacency.
Result<HalfedgeConnectivity> validate_base_domain_input(const TriMesh& input);

}  // namespace semiwave
