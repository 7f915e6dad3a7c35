// levels_for_mesh: J from the input and base sizes (encode_mesh.h states the rule).
#include <catch2/catch.hpp>
#include <cmath>

#include "codec/encoder/stream/encode_mesh.h"

using semiwave::stream::levels_for_mesh;

TEST_CASE("levels_for_mesh: 32x the input's faces, at most J = 5 and about 1M faces", "[stream]") {
  // The dev meshes' sizes (input faces, base faces with the fidelity rounds): J = 5.
  CHECK(levels_for_mesh(75408, 256) == 5);  // bunny00: 262k faces, 3.5x (capped at 5)
  CHECK(levels_for_mesh(19536, 534) == 5);  // camel
  CHECK(levels_for_mesh(5804, 348) == 5);   // cow
  CHECK(levels_for_mesh(4308, 474) == 5);   // bones: J = 4 would be 28x
  // Small inputs over a base close to their size stop at 32x.
  CHECK(levels_for_mesh(1000, 250) == 4);  // 4^3 * 250 = 16k = 16x; 4^4: 64k = 64x
  CHECK(levels_for_mesh(1000, 500) == 3);  // 32k = 32x
  // The input is its own base (identity fallback): J = 1.
  CHECK(levels_for_mesh(12, 12) == 1);
  CHECK(levels_for_mesh(500, 600) == 1);
  // A large base (cheese.off: 17,786 faces, a 6,500-face base over its refined copy): J = 4
  // would be 1.7M faces; J = 3 (416k) holds 4x the input, so the 1M-face cap applies.
  CHECK(levels_for_mesh(17786, 6500) == 3);
  // ... but never below 4x the input: 4M faces over a 300k-face base get J = 3 (19M faces).
  CHECK(levels_for_mesh(4000000, 300000) == 3);
  CHECK(levels_for_mesh(4000000, 30000) == 5);  // 31M faces: 7.7x, the cap on J
}

TEST_CASE("levels_for_mesh: the finest level is at least as fine as the input", "[stream]") {
  using semiwave::stream::automatic_base_faces;
  // bunny00 Loop-subdivided once, twice, three times over a ~250-face base: J = 6 (1M faces
  // for 302k and 1.2M; 262k at J = 5 would be coarser than the input).
  CHECK(levels_for_mesh(301632, 256) == 6);
  CHECK(levels_for_mesh(1206528, 300) == 6);  // 1.23M
  CHECK(levels_for_mesh(1206528, 256) == 7);  // 1.05M at J = 6 is still coarser
  // The format's and the decoder's limits: J <= 12, at most 2^26 finest faces.
  CHECK(levels_for_mesh(size_t{1} << 40, 20) == 10);  // 20 * 4^11 = 84M faces > 2^26
  CHECK(levels_for_mesh(size_t{1} << 40, 1) == 12);   // 4^12 = 16.8M faces
  // Base size: the tiling's own up to 250 * 4^6 = 1.02M input faces, then growing with it.
  CHECK(automatic_base_faces(75408) == 0);  // bunny00 and every dev mesh
  CHECK(automatic_base_faces(301632) == 0);
  CHECK(automatic_base_faces(1206528) == 369);   // 1.25 * 1206528 / 4^6
  CHECK(automatic_base_faces(4826112) == 1473);  // three subdivisions: J = 6 over ~1.5k faces
  CHECK(levels_for_mesh(4826112, 1473) == 6);    // 6.0M faces
}

TEST_CASE("remesh_rms_to_input: the RMS distance from the input's surface, over the diagonal",
          "[stream]") {
  using semiwave::TriMesh;
  using semiwave::stream::remesh_rms_to_input;
  // A unit square and the same square 0.01 above it: every input point is 0.01 away.
  const TriMesh square{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}}};
  TriMesh lifted = square;
  for (auto& p : lifted.positions) p.z += 0.01;
  CHECK(remesh_rms_to_input(square, square, 2.0) == Approx(0).margin(1e-12));
  CHECK(remesh_rms_to_input(square, lifted, 2.0) == Approx(0.005).epsilon(1e-9));
  // The input's points are area-uniform: a remesh covering half of the square leaves the other
  // half at distances up to 1 (RMS of the distance to the line x = 0.5 over x in [0.5, 1],
  // weighted by half the area: sqrt(0.5 * 1/12) = 0.204).
  const TriMesh half{{{0, 0, 0}, {0.5, 0, 0}, {0.5, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}}};
  CHECK(remesh_rms_to_input(square, half, 1.0) == Approx(std::sqrt(0.5 / 12)).epsilon(0.03));
}
