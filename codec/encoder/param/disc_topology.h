// Topology of a triangle patch, and the check that it is a disc (what parameterize() needs).
#pragma once

#include <string>
#include <vector>

#include "codec/common/halfedge.h"
#include "codec/common/status.h"

namespace semiwave::param {

struct PatchTopology {
  size_t components = 0;  // connected components of faces
  size_t boundary_loops = 0;
  long euler_characteristic = 0;  // V - E + F over referenced vertices
  long genus = 0;                 // (2 - chi - b) / 2, meaningful for one component
  size_t isolated_vertices = 0;   // vertices in no triangle
};

PatchTopology patch_topology(const HalfedgeConnectivity& adjacency);

// "disc", "closed surface (genus 1)", "2 boundary loops", "3 connected components",
// "1 boundary loop with 2 handles (genus 2)", ...
std::string describe_topology(const PatchTopology& topology);

// ok iff one component, one boundary loop, genus 0 and no isolated vertex; otherwise
// kInvalidMesh "patch is not a disc: <what it is>".
Status check_disc(const HalfedgeConnectivity& adjacency);

}  // namespace semiwave::param
