// Procedural semi-regular streams for tests, golden files and benchmarks, needing no input
// file and no remesher: an icosahedron base (coded with Draco), and a finest level sampled
// on a smooth displaced sphere at the hierarchy's exact dyadic domain points. Uses only
// +, -, *, / and sqrt, so the result is the same on every IEEE-754 machine.
#pragma once

#include "codec/encoder/stream/stream_writer.h"

namespace semiwave::stream {

// The icosahedron (12 vertices, 20 faces, radius ~1.9), optionally split 1-to-4 `splits`
// times and projected on the sphere (a larger base).
TriMesh procedural_base_mesh(int splits = 0);

// The displaced sphere: the radial projection of p scaled by 1 + a low-degree polynomial.
Vec3 procedural_surface_point(const Vec3& p);

// A complete StreamInput: base = procedural_base_mesh(base_splits) moved onto the surface,
// through Draco; target =
// procedural_surface_point of every finest-level domain point (barycentric on the decoded
// base), bbox of the target, `options` as given (options.levels decides J). coarse_base_bits
// > 0: format 2.0's base units, the base coded with those bits and refined to base_options'
// (code_coarse_base).
Result<StreamInput> procedural_stream_input(const StreamOptions& options, int base_splits = 0,
                                            const BaseMeshCoderOptions& base_options = {},
                                            int coarse_base_bits = 0);

}  // namespace semiwave::stream
