// Floater, "Parametrization and smooth approximation of surface triangulations", CAGD 14 (1997).
#include <algorithm>
#include <cmath>

#include "codec/encoder/param/weights.h"

namespace semiwave::param {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

// Angle between two nonzero vectors, accurate near 0 and pi (atan2 of |cross| and dot).
double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(norm(cross(a, b)), dot(a, b));
}

}  // namespace

bool shape_preserving_weights(const Vec3& center, const std::vector<Vec3>& ring,
                              std::vector<double>* weights) {
  const size_t d = ring.size();
  if (d < 3) return false;

  // Local geodesic polar map: p_k = |x_k - x_i| (cos phi_k, sin phi_k), angles scaled to 2 pi.
  std::vector<Vec3> edge(d);
  for (size_t k = 0; k < d; ++k) {
    edge[k] = ring[k] - center;
    if (!(norm(edge[k]) > 0.0)) return false;  // zero-length edge: no direction
  }
  std::vector<double> angle(d);
  double total = 0.0;
  for (size_t k = 0; k < d; ++k) {
    angle[k] = angle_between(edge[k], edge[(k + 1) % d]);
    total += angle[k];
  }
  if (!(total > 0.0) || !std::isfinite(total)) return false;  // flat, fully folded fan
  std::vector<Vec2> p(d);
  double phi = 0.0;
  for (size_t k = 0; k < d; ++k) {
    const double r = norm(edge[k]);
    p[k] = {r * std::cos(phi), r * std::sin(phi)};
    phi += kTwoPi * angle[k] / total;
  }

  // For each l: the triangle (p_l, p_r, p_r+1) that contains the origin. Among the candidates
  // take the one with the largest minimum barycentric coordinate, so the origin lying on a
  // segment (p_l, p_r) -- two candidates, identical coordinates -- is handled without a tie test.
  weights->assign(d, 0.0);
  for (size_t l = 0; l < d; ++l) {
    double best_min = -1.0;
    size_t best_r = d;
    double best_mu[3] = {0.0, 0.0, 0.0};
    for (size_t r = 0; r < d; ++r) {
      const size_t s = (r + 1) % d;
      if (r == l || s == l) continue;
      const Vec2 a = p[l], b = p[r], c = p[s];
      const double area = cross(b - a, c - a);
      if (!(area > 0.0)) continue;  // degenerate or clockwise: cannot contain the origin
      const double mu[3] = {cross(b, c) / area, cross(c, a) / area, cross(a, b) / area};
      const double smallest = std::min({mu[0], mu[1], mu[2]});
      if (smallest > best_min) {
        best_min = smallest;
        best_r = r;
        std::copy(mu, mu + 3, best_mu);
      }
    }
    // Tolerate rounding on a segment; a clearly negative coordinate means the origin is outside
    // the polygon of mapped neighbours (a scaled angle >= pi): not this formula's case.
    if (best_r == d || best_min < -1e-12) return false;
    double mu_sum = 0.0;
    for (double& m : best_mu) {
      m = std::max(m, 0.0);
      mu_sum += m;
    }
    (*weights)[l] += best_mu[0] / mu_sum;
    (*weights)[best_r] += best_mu[1] / mu_sum;
    (*weights)[(best_r + 1) % d] += best_mu[2] / mu_sum;
  }
  double sum = 0.0;
  for (double& w : *weights) {
    w /= static_cast<double>(d);
    sum += w;
  }
  // Each neighbour l gets at least mu_l > 0 from its own triangle unless the origin lies on the
  // opposite segment; a zero weight is still a valid convex combination but we require > 0.
  for (double& w : *weights) {
    if (!(w > 0.0)) return false;
    w /= sum;  // removes the last rounding so the row sums to one to machine precision
  }
  return true;
}

}  // namespace semiwave::param
