#include "codec/encoder/metric/surface_distance.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "tests/support/procedural_meshes.h"

using semiwave::DistanceOptions;
using semiwave::surface_distance;
using semiwave::SurfaceDistance;
using semiwave::SurfaceDistanceReference;
using semiwave::TriMesh;
using semiwave::Vec3;

namespace {

TriMesh translated(TriMesh m, const Vec3& t) {
  for (Vec3& p : m.positions) p += t;
  return m;
}

TriMesh scaled(TriMesh m, double s) {
  for (Vec3& p : m.positions) p *= s;
  return m;
}

DistanceOptions few_samples() {
  DistanceOptions o;
  o.samples = 20000;
  return o;
}

}  // namespace

TEST_CASE("a mesh against itself is at distance zero", "[metric]") {
  for (const TriMesh& m : {semiwave::test::icosphere(3), semiwave::test::torus(24, 12),
                           semiwave::test::planar_grid(10, 10, 0.3)}) {
    const SurfaceDistance d = surface_distance(m, m, few_samples());
    CHECK(d.rms == 0.0);
    CHECK(d.hausdorff == 0.0);
    CHECK(d.rms_ab == 0.0);
    CHECK(d.max_ba == 0.0);
    CHECK(d.psnr == std::numeric_limits<double>::infinity());
  }
}

TEST_CASE("a plane moved along its normal is at exactly the translation", "[metric]") {
  const TriMesh plane = semiwave::test::planar_grid(8, 8, 0.2);
  const double diagonal = std::sqrt(2.0);  // of [0,1]^2
  const double shift = 0.01;
  const SurfaceDistance d =
      surface_distance(plane, translated(plane, {0, 0, shift}), few_samples());
  const double expected = shift / diagonal;
  CHECK(d.rms == Approx(expected).epsilon(1e-9));
  CHECK(d.hausdorff == Approx(expected).epsilon(1e-9));
  CHECK(d.rms_ab == Approx(expected).epsilon(1e-9));
  CHECK(d.rms_ba == Approx(expected).epsilon(1e-9));
  CHECK(d.psnr == Approx(20 * std::log10(diagonal / shift)).epsilon(1e-9));
}

TEST_CASE("a closed surface translated sideways: Hausdorff is the translation", "[metric]") {
  // Samples of the torus's leading and trailing sides are |t| away from the other copy
  // (t small against the tube radius): the maximum is the translation, the RMS below it.
  const TriMesh torus = semiwave::test::torus(96, 48);
  const Vec3 t{0.01, 0.0, 0.0};
  const SurfaceDistance d = surface_distance(torus, translated(torus, t), few_samples());
  const double diagonal = semiwave::bounding_box(torus.positions).diagonal();
  CHECK(d.hausdorff == Approx(0.01 / diagonal).epsilon(0.03));
  CHECK(d.rms < d.hausdorff);
  CHECK(d.rms > 0.3 * d.hausdorff);
}

TEST_CASE("concentric spheres are the radius difference apart", "[metric]") {
  const TriMesh inner = semiwave::test::icosphere(5);  // radius 1, 20480 faces
  const TriMesh outer = scaled(inner, 1.01);
  const SurfaceDistance d = surface_distance(inner, outer, few_samples());
  const double diagonal = 2 * std::sqrt(3.0);  // bounding box of the unit sphere
  // The faces' sag (edge^2 / 8R ~ 1.5e-4) is the only departure from 0.01.
  CHECK(d.rms == Approx(0.01 / diagonal).epsilon(0.03));
  CHECK(d.hausdorff == Approx(0.01 / diagonal).epsilon(0.03));
  CHECK(d.rms_ab == Approx(d.rms_ba).epsilon(0.03));
}

TEST_CASE("a plane against a smaller plane: the one-sided values differ", "[metric]") {
  const TriMesh big = semiwave::test::planar_grid(16, 16);
  TriMesh small = semiwave::test::planar_grid(4, 4);
  for (Vec3& p : small.positions) p = {0.25 + 0.5 * p.x, 0.25 + 0.5 * p.y, 0};
  const SurfaceDistance d = surface_distance(big, small);
  const double diagonal = std::sqrt(2.0);
  // Small -> big: every sample lies on the big plane.
  CHECK(d.rms_ba == 0.0);
  CHECK(d.max_ba == 0.0);
  // Big -> small: the corner (0,0), a vertex, is sqrt(2)/4 from the square [1/4,3/4]^2.
  CHECK(d.max_ab == Approx(std::sqrt(2.0) / 4 / diagonal).epsilon(1e-9));
  // E[d^2] over the unit square = 2 * (2 * int_0^{1/4} s^2 ds) = 1/48.
  CHECK(d.rms_ab == Approx(std::sqrt(1.0 / 48) / diagonal).epsilon(0.02));
  CHECK(d.rms == d.rms_ab);
  CHECK(d.hausdorff == d.max_ab);
}

TEST_CASE("deterministic for a seed, and the prepared reference agrees", "[metric]") {
  const TriMesh sphere = semiwave::test::icosphere(3);
  TriMesh bumpy = sphere;
  for (size_t i = 0; i < bumpy.positions.size(); ++i) {
    bumpy.positions[i] *= 1.0 + 0.01 * std::sin(7.0 * static_cast<double>(i));
  }
  const SurfaceDistance a = surface_distance(sphere, bumpy, few_samples());
  const SurfaceDistance b = surface_distance(sphere, bumpy, few_samples());
  CHECK(a.rms == b.rms);
  CHECK(a.hausdorff == b.hausdorff);
  const SurfaceDistanceReference reference(sphere, few_samples());
  const SurfaceDistance c = reference.measure(bumpy);
  CHECK(c.rms == a.rms);
  CHECK(c.max_ab == a.max_ab);
  CHECK(c.max_ba == a.max_ba);
  DistanceOptions other = few_samples();
  other.seed = 2;
  const SurfaceDistance e = surface_distance(sphere, bumpy, other);
  CHECK(e.rms != a.rms);
  CHECK(e.rms == Approx(a.rms).epsilon(0.05));
}

TEST_CASE("an empty or degenerate surface is infinitely far", "[metric]") {
  const TriMesh sphere = semiwave::test::icosphere(2);
  const SurfaceDistance empty = surface_distance(sphere, TriMesh{}, few_samples());
  CHECK(std::isinf(empty.rms));
  CHECK(std::isinf(empty.hausdorff));
  CHECK(empty.psnr == -std::numeric_limits<double>::infinity());
  TriMesh flat;
  flat.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  flat.triangles = {{0, 1, 2}};
  CHECK(std::isinf(surface_distance(flat, sphere, few_samples()).rms));
  // A triangle with an index out of range is ignored, not a crash.
  TriMesh broken = sphere;
  broken.triangles.push_back({0, 1, 999999});
  CHECK(surface_distance(sphere, broken, few_samples()).rms == 0.0);
}
