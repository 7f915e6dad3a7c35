// A base domain for every manifold mesh, whatever its components' size and genus.
//
// The seed's Voronoi base domain (build_base_domain) is the default. It needs room: every tile a
// disc of input faces, two tiles sharing at most one chain, and so on (voronoi_tiling.h). Coarse
// components cannot meet those conditions (a cube's 12 faces, a 1,050-face genus-4 anchor whose
// handles are a few faces around), so each component whose tiling fails takes the first path
// below that succeeds:
//   1. kVoronoi: the seed's method on the component as it is.
//   2. kVoronoiRefined: the same on the component split 1-to-4 at its edge midpoints, once or
//      twice (the same piecewise-linear surface, 4x or 16x the faces: the tiles get room).
//   3. kIdentity: the component is its own base mesh, every chart one input triangle with the
//      identity parameterization. It always exists and meets the same contract (continuous,
//      bijective, Eck's conditions trivially: each base face's region is one triangle).
// The whole mesh is tiled first, as build_base_domain does, unless every component has fewer
// than DomainFallbackOptions::small_component_faces faces or one has fewer than 8 (the tiling
// refuses those); otherwise, or when that fails, each component is built on its own (with its
// area's share of the base-face target):
// - under small_component_faces it is its own base mesh: a tiling cannot coarsen it much (its
//   minimum is 4 sites per component) and loses what it has (the corpus's 10- to 44-face open
//   cubes, corners and tripods decoded at 27 to 45 dB through Voronoi bases of a few faces,
//   80 to 83 dB as their own). Small components of a larger mesh that tiles stay in its tiling:
//   as their own base, bones.off's nine (of 26) cost it 4 dB at 8 bpv in `semiwave rd` (the
//   base holds 3x the faces, so every prefix starts later);
// - under coarse_component_faces, when it does not tile as it is, it skips the refinement: the
//   corpus's coarse CAD parts (anchor, joint, part, pipe: 320 to 1,050 faces) decoded at 38 to
//   49 dB through refined Voronoi domains, exactly through their own faces.
// When the whole mesh tiles, the result is exactly build_base_domain's (the streams of meshes
// that tiled before are unchanged).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "codec/common/status.h"
#include "codec/common/tri_mesh.h"
#include "codec/encoder/base_domain/base_domain.h"

namespace semiwave {

struct DomainFallbackOptions {
  size_t small_component_faces = 64;     // fewer faces: the component is its own base mesh
  size_t coarse_component_faces = 2000;  // fewer, and no tiling as it is: its own base mesh
  int max_refinements = 2;               // 1-to-4 splits tried before the identity fallback
};

// Builds a base domain for `input`, one component at a time when the whole mesh does not tile.
// Preconditions: as build_base_domain (an oriented 2-manifold with finite positions, e.g. what
// repair_mesh returns). The result's components[] says which path each component took;
// site_vertex is kNoInputVertex for a base vertex that is a midpoint of a refined component.
// Errors: those of build_base_domain that no fallback answers (kInvalidMesh for a non-manifold
// or empty input, kInvalidArgument, kInternal: a broken invariant is never hidden by a fallback).
Result<BaseDomain> build_base_domain_for_any_mesh(const TriMesh& input,
                                                  const BaseDomainOptions& options = {},
                                                  const DomainFallbackOptions& fallback = {});

// The input split 1-to-4 at edge midpoints: the same surface, vertices 0..V-1 unchanged, then
// one new vertex per edge; each triangle (a, b, c) becomes (a, ab, ca), (ab, b, bc), (ca, bc, c),
// (ab, bc, ca). Precondition: a manifold triangle mesh (an edge is shared by at most 2 faces).
TriMesh split_at_midpoints(const TriMesh& mesh);

// The identity base domain of `mesh`: base = mesh, one single-triangle chart per face, every
// vertex mapped to a corner of its first face. Unreferenced vertices go to face 0, (0, 0).
BaseDomain identity_base_domain(const TriMesh& mesh);

}  // namespace semiwave
