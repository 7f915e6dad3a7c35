// Small procedural meshes: exact, tiny, no files needed. Unit tests and the benchmarks
// that need a known surface use them.
#pragma once

#include "codec/common/tri_mesh.h"

namespace semiwave {

// Icosahedron split 1-to-4 `subdivisions` times, vertices projected on the unit sphere.
// Closed, genus 0, consistently oriented outward.
TriMesh icosphere(int subdivisions);

// The unit cube [0, 1]^3, 12 triangles oriented outward (a closed polyhedron the Voronoi tiling
// cannot tile: too few faces).
TriMesh unit_cube();

// Torus with `major` x `minor` quads split into triangles (radii 1 and 0.35). Genus 1.
TriMesh torus(int major, int minor);

// Planar (z = 0) grid of nx x ny squares on [0,1]^2, each split into two triangles,
// with interior vertices optionally jittered by up to `jitter` of a cell. One boundary.
TriMesh planar_grid(int nx, int ny, double jitter = 0.0, unsigned seed = 1);

}  // namespace semiwave
