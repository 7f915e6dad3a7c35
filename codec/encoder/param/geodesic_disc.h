// Cutting a disc-topology patch out of a mesh around a vertex, by geodesic (Dijkstra) distance.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "codec/common/halfedge.h"
#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"

namespace semiwave::param {

struct GeodesicDisc {
  TriMesh patch;                        // compact: only the disc's vertices and faces
  std::vector<uint32_t> source_vertex;  // per patch vertex: its vertex in the input mesh
  std::vector<uint32_t> source_face;    // per patch face: its face in the input mesh
  uint32_t center = 0;                  // the centre as a patch vertex (see below)
};

// Grows a face region from `center` in order of Dijkstra distance (along edges, Euclidean
// lengths; a face's key is the largest distance of its corners) until it has at least
// `target_vertices` vertices or cannot grow. A face joins only if the region stays a disc: it
// shares exactly one edge with the region and its third corner is new, or it shares two edges
// (fills a notch). Faces refused (they would pinch the boundary, close a handle or a hole) are
// retried when a neighbour joins. So the result is always one component with one boundary loop
// and genus 0, of about target_vertices vertices (fewer when the mesh is smaller; then the
// region stops where growing on would break the disc property, e.g. before closing a sphere).
// Finally every interior edge joining two boundary vertices (ear triangles, bottlenecks) is cut
// away, keeping the larger side: such an edge makes a triangle collinear when its endpoints land
// on one side of a polygon boundary, the one way a convex-combination map onto a (not strictly)
// convex polygon degenerates. This makes the patch somewhat smaller than the target.
// Patch vertices are numbered in the order they joined (centre first), faces likewise; `center`
// is kInvalid if cleaning cut the centre away (only possible for tiny targets).
// Errors: kInvalidArgument if `center` is out of range or in no face, or target_vertices < 3.
Result<GeodesicDisc> cut_geodesic_disc(const TriMesh& mesh, const HalfedgeConnectivity& adjacency,
                                       uint32_t center, size_t target_vertices);

// Dijkstra distance along edges from `source` to every vertex (infinity if unreachable).
std::vector<double> edge_geodesic_distance(const TriMesh& mesh,
                                           const HalfedgeConnectivity& adjacency, uint32_t source);

}  // namespace semiwave::param
