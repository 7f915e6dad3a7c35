// The procedural meshes of codec/encoder/mesh/procedural_meshes.h under the tests' namespace.
#pragma once

#include "codec/encoder/mesh/procedural_meshes.h"

namespace semiwave::test {

using semiwave::icosphere;
using semiwave::planar_grid;
using semiwave::torus;
using semiwave::unit_cube;

}  // namespace semiwave::test
