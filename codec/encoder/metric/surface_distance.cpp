#include "codec/encoder/metric/surface_distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace semiwave {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle3 = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle3>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

Point to_point(const Vec3& p) { return Point(p.x, p.y, p.z); }

// Uniform double in [0, 1) from the top 53 bits: identical on every standard library.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// splitmix64: derives independent generator seeds for the two surfaces from one user seed.
uint64_t mix_seed(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// One surface: its triangles (for the tree), its random samples and its vertices.
struct Surface {
  std::vector<Triangle3> triangles;  // positive-area and degenerate alike
  std::vector<Point> samples;        // area-uniform, grouped by triangle (spatially coherent)
  std::vector<Point> vertices;       // referenced vertices only
  double total_area = 0;
  Tree tree;

  bool usable() const { return total_area > 0; }
};

// The triangles area sampling and the trees use: every index in range, every corner finite.
bool usable_triangle(const TriMesh& mesh, const Triangle& t) {
  const size_t n = mesh.positions.size();
  return t[0] < n && t[1] < n && t[2] < n && is_finite(mesh.positions[t[0]]) &&
         is_finite(mesh.positions[t[1]]) && is_finite(mesh.positions[t[2]]);
}

std::vector<Vec3> area_samples(const TriMesh& mesh, size_t sample_count, uint64_t rng_seed,
                               double* total_area) {
  std::vector<const Triangle*> kept;
  std::vector<double> cumulative_area;
  kept.reserve(mesh.triangles.size());
  cumulative_area.reserve(mesh.triangles.size());
  double total = 0;
  for (const Triangle& t : mesh.triangles) {
    if (!usable_triangle(mesh, t)) continue;
    const Vec3& a = mesh.positions[t[0]];
    total += 0.5 * norm(cross(mesh.positions[t[1]] - a, mesh.positions[t[2]] - a));
    kept.push_back(&t);
    cumulative_area.push_back(total);
  }
  if (total_area) *total_area = total;
  std::vector<Vec3> samples;
  if (!(total > 0)) return samples;
  // Draw the triangle of every sample first and sort: the same distribution as drawing them
  // in sequence, and one pass over the cumulative areas instead of a search per sample.
  std::mt19937_64 rng(rng_seed);
  std::vector<double> picks(sample_count);
  for (double& p : picks) p = uniform01(rng) * total;
  std::sort(picks.begin(), picks.end());
  samples.reserve(sample_count);
  size_t triangle = 0;
  for (double p : picks) {
    while (triangle + 1 < cumulative_area.size() && cumulative_area[triangle] <= p) ++triangle;
    const Triangle& t = *kept[triangle];
    const Vec3& a = mesh.positions[t[0]];
    const Vec3& b = mesh.positions[t[1]];
    const Vec3& c = mesh.positions[t[2]];
    // Uniform point in a triangle (Osada et al. 2002): sqrt on the first coordinate.
    const double r1 = std::sqrt(uniform01(rng));
    const double r2 = uniform01(rng);
    const double wa = 1 - r1, wb = r1 * (1 - r2), wc = r1 * r2;
    samples.push_back({wa * a.x + wb * b.x + wc * c.x, wa * a.y + wb * b.y + wc * c.y,
                       wa * a.z + wb * b.z + wc * c.z});
  }
  return samples;
}

void build_surface(const TriMesh& mesh, size_t sample_count, uint64_t seed, Surface& s) {
  s.triangles.reserve(mesh.triangles.size());
  std::vector<char> referenced(mesh.positions.size(), 0);
  for (const Triangle& t : mesh.triangles) {
    if (!usable_triangle(mesh, t)) continue;  // a corrupt index names no point: ignore it
    s.triangles.emplace_back(to_point(mesh.positions[t[0]]), to_point(mesh.positions[t[1]]),
                             to_point(mesh.positions[t[2]]));
    for (uint32_t v : t) referenced[v] = 1;
  }
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    if (referenced[v]) s.vertices.push_back(to_point(mesh.positions[v]));
  }
  const std::vector<Vec3> samples = area_samples(mesh, sample_count, mix_seed(seed), &s.total_area);
  if (!s.usable()) return;
  s.samples.reserve(samples.size());
  for (const Vec3& p : samples) s.samples.push_back(to_point(p));
  s.tree.insert(s.triangles.cbegin(), s.triangles.cend());
  s.tree.build();
  s.tree.accelerate_distance_queries();
}

struct OneSided {
  double rms = kInfinity, max = kInfinity;  // absolute units
};

// Distances below this fraction of the diagonal are the rounding of a sample's barycentric
// construction (a mesh against itself gives ~1e-17), not geometry: they count as zero.
constexpr double kRoundingFloor = 1e-12;

// Samples (and vertices) of `from` against the triangles of `to`.
OneSided one_sided(const Surface& from, const Surface& to, double diagonal) {
  OneSided r;
  if (!from.usable() || !to.usable()) return r;
  const double floor_squared = (kRoundingFloor * diagonal) * (kRoundingFloor * diagonal);
  double sum = 0, max_squared = 0;
  // The tree's own KD-tree hints: measured 5x faster on bunny00 than chaining the previous
  // sample's closest point, even with samples grouped by triangle.
  for (const Point& p : from.samples) {
    double d2 = to.tree.squared_distance(p);
    if (d2 < floor_squared) d2 = 0;
    sum += d2;
    max_squared = std::max(max_squared, d2);
  }
  for (const Point& p : from.vertices) {
    const double d2 = to.tree.squared_distance(p);
    if (d2 >= floor_squared) max_squared = std::max(max_squared, d2);
  }
  if (from.samples.empty()) {  // samples = 0: the vertices are all there is to average
    for (const Point& p : from.vertices) {
      const double d2 = to.tree.squared_distance(p);
      if (d2 >= floor_squared) sum += d2;
    }
    r.rms = std::sqrt(sum / static_cast<double>(from.vertices.size()));
  } else {
    r.rms = std::sqrt(sum / static_cast<double>(from.samples.size()));
  }
  r.max = std::sqrt(max_squared);
  return r;
}

}  // namespace

struct SurfaceDistanceReference::Impl {
  DistanceOptions options;
  Surface reference;
  double diagonal = 0;
};

SurfaceDistanceReference::SurfaceDistanceReference(const TriMesh& reference,
                                                   const DistanceOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->diagonal = bounding_box(reference.positions).diagonal();
  build_surface(reference, options.samples, options.seed, impl_->reference);
}

SurfaceDistanceReference::~SurfaceDistanceReference() = default;
SurfaceDistanceReference::SurfaceDistanceReference(SurfaceDistanceReference&&) noexcept = default;
SurfaceDistanceReference& SurfaceDistanceReference::operator=(SurfaceDistanceReference&&) noexcept =
    default;

SurfaceDistance SurfaceDistanceReference::measure(const TriMesh& test_mesh) const {
  Surface test;
  // A different stream from the reference's, but fixed by the same user seed.
  build_surface(test_mesh, impl_->options.samples, impl_->options.seed ^ 0x5eed5eed5eed5eedull,
                test);
  SurfaceDistance d;
  const double diagonal = impl_->diagonal;
  if (!impl_->reference.usable() || !test.usable() || !(diagonal > 0) || !std::isfinite(diagonal)) {
    d.rms = d.hausdorff = d.rms_ab = d.rms_ba = d.max_ab = d.max_ba = kInfinity;
    d.psnr = -kInfinity;
    return d;
  }
  const OneSided ab = one_sided(impl_->reference, test, diagonal);
  const OneSided ba = one_sided(test, impl_->reference, diagonal);
  d.rms_ab = ab.rms / diagonal;
  d.rms_ba = ba.rms / diagonal;
  d.max_ab = ab.max / diagonal;
  d.max_ba = ba.max / diagonal;
  d.rms = std::max(d.rms_ab, d.rms_ba);
  d.hausdorff = std::max(d.max_ab, d.max_ba);
  d.psnr = d.rms > 0 ? -20.0 * std::log10(d.rms) : kInfinity;
  return d;
}

SurfaceDistance surface_distance(const TriMesh& reference, const TriMesh& test,
                                 const DistanceOptions& options) {
  return SurfaceDistanceReference(reference, options).measure(test);
}

std::vector<double> point_distances(const TriMesh& mesh, const std::vector<Vec3>& points) {
  Surface surface;
  build_surface(mesh, 0, 0, surface);
  std::vector<double> out(points.size(), kInfinity);
  if (!surface.usable()) return out;
  for (size_t i = 0; i < points.size(); ++i) {
    out[i] = std::sqrt(surface.tree.squared_distance(to_point(points[i])));
  }
  return out;
}

std::vector<Vec3> area_uniform_samples(const TriMesh& mesh, size_t count, uint64_t seed) {
  return area_samples(mesh, count, mix_seed(seed), nullptr);
}

}  // namespace semiwave
