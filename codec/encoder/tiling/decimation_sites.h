// Site candidates from quadric decimation: the input vertices that survive OpenMesh's quadric
// edge-collapse decimation (Garland and Heckbert 1997) down to a given vertex count. Decimation
// keeps the vertices a coarse mesh needs most (tips of protrusions, curved regions, crease ends),
// so sites taken there give a base mesh closer to a decimated one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "codec/common/tri_mesh.h"

namespace semiwave {

// Indices of the input vertices still referenced after halfedge collapses towards
// `target_vertices` vertices (a collapse keeps a vertex at its input position), in increasing
// order. The decimater stops early when no legal collapse remains, so more may be returned;
// every referenced vertex when target_vertices >= their count. Faces OpenMesh cannot add
// (non-manifold ones) are skipped. Preconditions: triangle indices < positions.size().
// Deterministic. Cost: O(F log F); about 1.3 s of CPU for the 75k-face bunny, three times the
// rest of its tiling (meshoptimizer's simplifier is 25 times faster, but its sites measured
// worse: bones 4 to 9 dB lower at 4 and 8 bpv, ChineseDragon-10kv 5 dB at 1 bpv).
std::vector<uint32_t> decimation_survivors(const TriMesh& mesh, size_t target_vertices);

}  // namespace semiwave
