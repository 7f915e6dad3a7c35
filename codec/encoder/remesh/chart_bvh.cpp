#include "codec/encoder/remesh/chart_bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "codec/common/triangle_closest_point.h"

namespace semiwave {
namespace {

constexpr uint32_t kLeafSize = 4;

void grow(const Vec3& p, Vec3* lo, Vec3* hi) {
  for (int k = 0; k < 3; ++k) {
    (*lo)[k] = std::min((*lo)[k], p[k]);
    (*hi)[k] = std::max((*hi)[k], p[k]);
  }
}

// Whether the line segment origin + t * direction, |t| <= t_max, meets the box.
bool line_meets_box(const Vec3& o, const Vec3& d, double t_max, const Vec3& lo, const Vec3& hi) {
  double t0 = -t_max, t1 = t_max;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0.0) {
      if (o[k] < lo[k] || o[k] > hi[k]) return false;
      continue;
    }
    double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return false;
  }
  return true;
}

double box_distance2(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double e = std::max({lo[k] - p[k], 0.0, p[k] - hi[k]});
    d2 += e * e;
  }
  return d2;
}

}  // namespace

ChartBvh::ChartBvh(const Chart& chart) : chart_(&chart) {
  const auto n = static_cast<uint32_t>(chart.triangles.size());
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0u);
  std::vector<Vec3> centroids(n);
  for (uint32_t t = 0; t < n; ++t) {
    const Triangle& tri = chart.triangles[t];
    centroids[t] = (1.0 / 3.0) * (chart.xyz[tri[0]] + chart.xyz[tri[1]] + chart.xyz[tri[2]]);
  }
  nodes_.reserve(2 * static_cast<size_t>(n) / kLeafSize + 2);
  if (n > 0) build(0, n, &centroids);
}

uint32_t ChartBvh::build(uint32_t first, uint32_t count, std::vector<Vec3>* centroids) {
  const auto index = static_cast<uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Node node;
  node.lo = {HUGE_VAL, HUGE_VAL, HUGE_VAL};
  node.hi = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  Vec3 clo = node.lo, chi = node.hi;
  for (uint32_t i = first; i < first + count; ++i) {
    const Triangle& tri = chart_->triangles[order_[i]];
    for (uint32_t v : tri) grow(chart_->xyz[v], &node.lo, &node.hi);
    grow((*centroids)[order_[i]], &clo, &chi);
  }
  if (count <= kLeafSize) {
    node.first = first;
    node.count = count;
    nodes_[index] = node;
    return index;
  }
  int axis = 0;
  for (int k = 1; k < 3; ++k) {
    if (chi[k] - clo[k] > chi[axis] - clo[axis]) axis = k;
  }
  const uint32_t mid = first + count / 2;
  // Median split, ties broken by triangle index: deterministic on every platform.
  std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + first + count,
                   [&](uint32_t a, uint32_t b) {
                     const double ca = (*centroids)[a][axis], cb = (*centroids)[b][axis];
                     return ca < cb || (ca == cb && a < b);
                   });
  node.left = build(first, mid - first, centroids);
  node.right = build(mid, first + count - mid, centroids);
  nodes_[index] = node;
  return index;
}

void ChartBvh::pierce(const Vec3& origin, const Vec3& direction, double t_max,
                      std::vector<Hit>* hits) const {
  hits->clear();
  if (nodes_.empty()) return;
  std::vector<uint32_t> stack{0};
  while (!stack.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    if (!line_meets_box(origin, direction, t_max, node.lo, node.hi)) continue;
    if (node.count == 0) {
      stack.push_back(node.right);
      stack.push_back(node.left);
      continue;
    }
    for (uint32_t i = node.first; i < node.first + node.count; ++i) {
      const uint32_t t = order_[i];
      const Triangle& tri = chart_->triangles[t];
      const Vec3& a = chart_->xyz[tri[0]];
      const Vec3 e1 = chart_->xyz[tri[1]] - a, e2 = chart_->xyz[tri[2]] - a;
      // Moller-Trumbore, for a line (t of either sign).
      const Vec3 p = cross(direction, e2);
      const double det = dot(e1, p);
      if (!(std::fabs(det) > 1e-300)) continue;
      const double inv = 1.0 / det;
      const Vec3 s = origin - a;
      const double u = dot(s, p) * inv;
      if (u < 0.0 || u > 1.0) continue;
      const Vec3 q = cross(s, e1);
      const double v = dot(direction, q) * inv;
      if (v < 0.0 || u + v > 1.0) continue;
      const double tt = dot(e2, q) * inv;
      if (std::fabs(tt) > t_max) continue;
      Hit h;
      h.triangle = t;
      h.t = tt;
      h.bary[0] = 1.0 - u - v;
      h.bary[1] = u;
      h.bary[2] = v;
      hits->push_back(h);
    }
  }
}

ChartBvh::Hit ChartBvh::closest(const Vec3& p, double* distance2) const {
  Hit best;
  double best_d2 = HUGE_VAL;
  std::vector<uint32_t> stack{0};
  while (!stack.empty() && !nodes_.empty()) {
    const Node& node = nodes_[stack.back()];
    stack.pop_back();
    if (box_distance2(p, node.lo, node.hi) > best_d2) continue;
    if (node.count == 0) {
      const Node& l = nodes_[node.left];
      const Node& r = nodes_[node.right];
      // Nearer child last: visited first.
      if (box_distance2(p, l.lo, l.hi) < box_distance2(p, r.lo, r.hi)) {
        stack.push_back(node.right);
        stack.push_back(node.left);
      } else {
        stack.push_back(node.left);
        stack.push_back(node.right);
      }
      continue;
    }
    for (uint32_t i = node.first; i < node.first + node.count; ++i) {
      const uint32_t t = order_[i];
      const Triangle& tri = chart_->triangles[t];
      const Vec3 &a = chart_->xyz[tri[0]], &b = chart_->xyz[tri[1]], &c = chart_->xyz[tri[2]];
      const std::array<double, 3> w = closest_on_triangle(p, a, b, c);
      const double d2 = squared_norm(w[0] * a + w[1] * b + w[2] * c - p);
      if (d2 < best_d2) {
        best_d2 = d2;
        best.triangle = t;
        best.bary[0] = w[0];
        best.bary[1] = w[1];
        best.bary[2] = w[2];
      }
    }
  }
  if (distance2 != nullptr) *distance2 = best_d2;
  return best;
}

Vec2 ChartBvh::uv(const Hit& h) const {
  const Triangle& tri = chart_->triangles[h.triangle];
  return h.bary[0] * chart_->uv[tri[0]] + h.bary[1] * chart_->uv[tri[1]] +
         h.bary[2] * chart_->uv[tri[2]];
}

Vec3 ChartBvh::xyz(const Hit& h) const {
  const Triangle& tri = chart_->triangles[h.triangle];
  return h.bary[0] * chart_->xyz[tri[0]] + h.bary[1] * chart_->xyz[tri[1]] +
         h.bary[2] * chart_->xyz[tri[2]];
}

}  // namespace semiwave
