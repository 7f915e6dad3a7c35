#include "codec/encoder/remesh/remesh_quality.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

namespace semiwave {

TriangleQuality triangle_quality(const TriMesh& mesh) {
  TriangleQuality q;
  if (mesh.triangles.empty()) return q;
  constexpr double kDegrees = 180.0 / 3.14159265358979323846;
  std::vector<double> min_angles;
  min_angles.reserve(mesh.triangles.size());
  double sum = 0.0, sum_squares = 0.0;
  size_t edges = 0;
  for (const Triangle& t : mesh.triangles) {
    double smallest = 180.0;
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = mesh.positions[t[k]];
      const Vec3 e1 = mesh.positions[t[(k + 1) % 3]] - p;
      const Vec3 e2 = mesh.positions[t[(k + 2) % 3]] - p;
      const double angle = std::atan2(norm(cross(e1, e2)), dot(e1, e2)) * kDegrees;
      smallest = std::min(smallest, angle);
      const double length = norm(e1);
      sum += length;
      sum_squares += length * length;
      ++edges;
    }
    min_angles.push_back(smallest);
  }
  const size_t p05 = min_angles.size() / 20;
  std::nth_element(min_angles.begin(), min_angles.begin() + p05, min_angles.end());
  q.min_angle_p05_degrees = min_angles[p05];
  q.min_angle_degrees = *std::min_element(min_angles.begin(), min_angles.end());
  const double mean = sum / static_cast<double>(edges);
  const double variance = std::max(0.0, sum_squares / static_cast<double>(edges) - mean * mean);
  q.edge_length_cv = mean > 0 ? std::sqrt(variance) / mean : 0.0;
  return q;
}

namespace {

// Uniform double in [0, 1) from the top 53 bits (as the metric: identical on every library).
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

Quantiles quantiles(const std::vector<double>& v) {
  Quantiles q;
  if (v.empty()) return q;
  q.p50 = quantile(v, 0.5);
  q.p90 = quantile(v, 0.9);
  q.p99 = quantile(v, 0.99);
  q.max = *std::max_element(v.begin(), v.end());
  return q;
}

std::vector<double> ranks(const std::vector<double>& x) {
  std::vector<size_t> order(x.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return x[a] < x[b]; });
  std::vector<double> r(x.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && x[order[j + 1]] == x[order[i]]) ++j;
    const double average = 0.5 * static_cast<double>(i + j);
    for (size_t k = i; k <= j; ++k) r[order[k]] = average;
    i = j + 1;
  }
  return r;
}

}  // namespace

double pearson_correlation(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = std::min(x.size(), y.size());
  if (n < 2) return 0;
  double mx = 0, my = 0;
  for (size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < n; ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (!(sxx > 0) || !(syy > 0)) return 0;
  return sxy / std::sqrt(sxx * syy);
}

double spearman_correlation(const std::vector<double>& x, const std::vector<double>& y) {
  return pearson_correlation(ranks(x), ranks(y));
}

CoverageSamples sample_charts(const std::vector<Chart>& charts, size_t random_samples,
                              uint64_t seed) {
  CoverageSamples s;
  std::vector<double> cumulative;  // over every chart triangle, charts in order
  std::vector<std::pair<uint32_t, uint32_t>> triangle_of;  // (chart, triangle)
  double total = 0;
  size_t vertices = 0;
  for (const Chart& c : charts) vertices += c.xyz.size();
  s.points.reserve(vertices + random_samples);
  for (uint32_t f = 0; f < charts.size(); ++f) {
    const Chart& c = charts[f];
    for (const Vec3& p : c.xyz) {
      s.points.push_back(p);
      s.face.push_back(f);
      s.random.push_back(0);
    }
    for (uint32_t t = 0; t < c.triangles.size(); ++t) {
      const Triangle& tri = c.triangles[t];
      total += 0.5 * norm(cross(c.xyz[tri[1]] - c.xyz[tri[0]], c.xyz[tri[2]] - c.xyz[tri[0]]));
      cumulative.push_back(total);
      triangle_of.emplace_back(f, t);
    }
  }
  if (!(total > 0)) return s;
  std::mt19937_64 rng(seed);
  std::vector<double> picks(random_samples);
  for (double& p : picks) p = uniform01(rng) * total;
  std::sort(picks.begin(), picks.end());
  size_t k = 0;
  for (double p : picks) {
    while (k + 1 < cumulative.size() && cumulative[k] <= p) ++k;
    const auto [f, t] = triangle_of[k];
    const Chart& c = charts[f];
    const Triangle& tri = c.triangles[t];
    const double r1 = std::sqrt(uniform01(rng)), r2 = uniform01(rng);  // Osada et al. 2002
    s.points.push_back((1 - r1) * c.xyz[tri[0]] + (r1 * (1 - r2)) * c.xyz[tri[1]] +
                       (r1 * r2) * c.xyz[tri[2]]);
    s.face.push_back(f);
    s.random.push_back(1);
  }
  return s;
}

std::vector<FaceCoverage> RemeshCoverage::worst(size_t count) const {
  std::vector<FaceCoverage> sorted = faces;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const FaceCoverage& a, const FaceCoverage& b) { return a.max > b.max; });
  if (sorted.size() > count) sorted.resize(count);
  return sorted;
}

RemeshCoverage remesh_coverage(const std::vector<Chart>& charts, const CoverageSamples& samples,
                               const std::vector<double>& distances, double diagonal,
                               double remesh_area) {
  RemeshCoverage r;
  const size_t n = charts.size();
  r.faces.resize(n);
  std::vector<double> sum_squares(n, 0), max_seen(n, -1);
  std::vector<size_t> random_count(n, 0);
  double total_squares = 0;
  size_t total_random = 0;
  for (size_t i = 0; i < samples.points.size() && i < distances.size(); ++i) {
    const uint32_t f = samples.face[i];
    const double d = distances[i] / diagonal;
    if (d > max_seen[f]) {
      max_seen[f] = d;
      r.faces[f].worst_point = samples.points[i];
    }
    r.max = std::max(r.max, d);
    if (samples.random[i]) {
      sum_squares[f] += d * d;
      ++random_count[f];
      total_squares += d * d;
      ++total_random;
    }
  }
  r.samples = std::min(samples.points.size(), distances.size());
  r.rms = total_random > 0 ? std::sqrt(total_squares / static_cast<double>(total_random)) : 0;
  std::vector<double> maxima, rmss, l2s, linfs, p95s, shares;
  for (uint32_t f = 0; f < n; ++f) {
    FaceCoverage& c = r.faces[f];
    c.face = f;
    c.max = std::max(0.0, max_seen[f]);
    c.rms =
        random_count[f] > 0 ? std::sqrt(sum_squares[f] / static_cast<double>(random_count[f])) : 0;
    c.stretch = chart_stretch(charts[f]);
    r.input_area += c.stretch.surface_area;
  }
  for (FaceCoverage& c : r.faces) {
    c.area_share =
        r.input_area > 0 ? c.stretch.surface_area * static_cast<double>(n) / r.input_area : 0;
    maxima.push_back(c.max);
    rmss.push_back(c.rms);
    l2s.push_back(c.stretch.l2);
    linfs.push_back(c.stretch.linf);
    p95s.push_back(c.stretch.linf_p95);
    shares.push_back(c.area_share);
  }
  r.face_max = quantiles(maxima);
  r.face_rms = quantiles(rmss);
  r.stretch_l2 = quantiles(l2s);
  r.stretch_linf = quantiles(linfs);
  r.stretch_linf_p95 = quantiles(p95s);
  r.area_share = quantiles(shares);
  r.pearson_l2 = pearson_correlation(l2s, maxima);
  r.spearman_l2 = spearman_correlation(l2s, maxima);
  r.pearson_linf = pearson_correlation(linfs, maxima);
  r.spearman_linf = spearman_correlation(linfs, maxima);
  r.pearson_linf_p95 = pearson_correlation(p95s, maxima);
  r.spearman_linf_p95 = spearman_correlation(p95s, maxima);
  r.pearson_area = pearson_correlation(shares, maxima);
  r.spearman_area = spearman_correlation(shares, maxima);
  r.remesh_area = remesh_area;
  r.area_ratio = r.input_area > 0 ? remesh_area / r.input_area : 0;
  return r;
}

}  // namespace semiwave
