// Loop's vertex rule as a lifting update (WaveletUpdate::kLoopVertex): zero details give
// plain Loop subdivision (checked against an independent implementation written here from
// the level's triangles), analysis inverts synthesis, and the closed loop's error follows
// the contraction closed_loop.h states.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <map>
#include <utility>
#include <vector>

#include "codec/common/quantization.h"
#include "codec/common/semi_regular.h"
#include "codec/common/wavelet.h"
#include "codec/encoder/wavelet/analysis.h"
#include "codec/encoder/wavelet/closed_loop.h"
#include "codec/encoder/wavelet/quantize.h"
#include "tests/codec/encoder/wavelet/fixtures.h"
#include "tests/codec/encoder/wavelet/real_remesh.h"

using namespace semiwave;
using semiwave::test::Surface;

namespace {

constexpr double kPi = 3.14159265358979323846;

// One step of Loop (1987) subdivision from the triangle list alone: odd vertices by the
// edge rule (boundary: midpoint), even ones by (1 - n beta) v + beta sum of neighbours with
// Loop's beta, boundary vertices 3/4 v + 1/8 (both boundary neighbours). New vertices are
// placed where the hierarchy numbers them (its parents list names their edge).
std::vector<Vec3> loop_subdivide(const std::vector<Vec3>& coarse,
                                 const std::vector<Triangle>& triangles,
                                 const std::vector<std::array<uint32_t, 2>>& parents,
                                 size_t* boundary_vertices) {
  std::map<std::pair<uint32_t, uint32_t>, std::vector<uint32_t>> opposite;  // edge -> apexes
  for (const Triangle& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = t[k], b = t[(k + 1) % 3];
      opposite[{std::min(a, b), std::max(a, b)}].push_back(t[(k + 2) % 3]);
    }
  }
  std::vector<std::vector<uint32_t>> neighbours(coarse.size()), boundary(coarse.size());
  for (const auto& [edge, apexes] : opposite) {
    neighbours[edge.first].push_back(edge.second);
    neighbours[edge.second].push_back(edge.first);
    if (apexes.size() == 1) {
      boundary[edge.first].push_back(edge.second);
      boundary[edge.second].push_back(edge.first);
    }
  }
  std::vector<Vec3> fine(coarse.size() + parents.size());
  *boundary_vertices = 0;
  for (size_t v = 0; v < coarse.size(); ++v) {
    if (boundary[v].empty()) {
      const double n = static_cast<double>(neighbours[v].size());
      const double inner = 3.0 / 8.0 + std::cos(2.0 * kPi / n) / 4.0;
      const double beta = (5.0 / 8.0 - inner * inner) / n;
      Vec3 sum;
      for (uint32_t u : neighbours[v]) sum += coarse[u];
      fine[v] = (1.0 - n * beta) * coarse[v] + beta * sum;
    } else if (boundary[v].size() == 2) {
      ++*boundary_vertices;
      fine[v] = 0.75 * coarse[v] + 0.125 * (coarse[boundary[v][0]] + coarse[boundary[v][1]]);
    } else {
      fine[v] = coarse[v];
    }
  }
  for (size_t o = 0; o < parents.size(); ++o) {
    const auto [a, b] = parents[o];
    const auto& apexes = opposite.at({std::min(a, b), std::max(a, b)});
    fine[coarse.size() + o] =
        apexes.size() == 1
            ? 0.5 * (coarse[a] + coarse[b])
            : 0.375 * (coarse[a] + coarse[b]) + 0.125 * (coarse[apexes[0]] + coarse[apexes[1]]);
  }
  return fine;
}

double max_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  REQUIRE(a.size() == b.size());
  double m = 0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, distance(a[i], b[i]));
  return m;
}

// Synthesis with zero details, level after level, against loop_subdivide of the same
// coarse level; returns the number of boundary vertices the reference met.
size_t check_zero_detail_is_loop_subdivision(const SemiRegularHierarchy& h,
                                             const std::vector<Vec3>& base) {
  const double diag = bounding_box(base).diagonal();
  std::vector<Vec3> ours = base, reference = base, next;
  size_t boundary_vertices = 0;
  for (int j = 1; j <= h.levels(); ++j) {
    INFO("level " << j);
    auto s = build_level_stencil(WaveletTransform::kLoop, h, j, WaveletUpdate::kLoopVertex);
    REQUIRE(s.is_ok());
    const std::vector<Vec3> zero(s.value().new_count());
    REQUIRE(synthesize_level(s.value(), WaveletUpdate::kLoopVertex, ours, zero, &next).is_ok());
    ours.swap(next);
    size_t boundary = 0;
    reference = loop_subdivide(reference, h.triangles(j - 1), h.parents(j), &boundary);
    boundary_vertices += boundary;
    CHECK(max_distance(ours, reference) <= 1e-12 * diag);
  }
  // And it is not the interpolating scheme: the base vertices moved.
  CHECK(max_distance(std::vector<Vec3>(ours.begin(), ours.begin() + base.size()), base) >
        1e-3 * diag);
  return boundary_vertices;
}

}  // namespace

TEST_CASE("Loop vertex weights: w_n = 8 beta_n / 5, 1 - n w_n in (0, 1)", "[wavelet][loop]") {
  CHECK(loop_vertex_weight(6) == Approx(8.0 / 5.0 * (1.0 / 16.0)).epsilon(1e-15));
  CHECK(1.0 - 3 * loop_vertex_weight(3) == Approx(0.1).epsilon(1e-14));
  CHECK(1.0 - 6 * loop_vertex_weight(6) == Approx(0.4).epsilon(1e-14));
  for (uint32_t n = 1; n <= 64; ++n) {
    const double r = 1.0 - n * loop_vertex_weight(n);
    CHECK(r > 0.0);
    CHECK(r < 1.0);
  }
}

TEST_CASE("Loop vertex update: zero details give Loop subdivision (icosphere, grid)",
          "[wavelet][loop]") {
  const TriMesh sphere = test::icosphere(0);
  auto hs = SemiRegularHierarchy::build(12, sphere.triangles, 4);
  REQUIRE(hs.is_ok());
  CHECK(check_zero_detail_is_loop_subdivision(hs.value(), sphere.positions) == 0);

  TriMesh grid = test::planar_grid(4, 3);
  for (Vec3& p : grid.positions) p.z = 0.3 * std::sin(2 * p.x) * std::cos(3 * p.y);  // not flat
  auto hg =
      SemiRegularHierarchy::build(static_cast<uint32_t>(grid.positions.size()), grid.triangles, 3);
  REQUIRE(hg.is_ok());
  CHECK(check_zero_detail_is_loop_subdivision(hg.value(), grid.positions) > 0);
}

TEST_CASE("Loop vertex update: zero details give Loop subdivision (mushroom remesh)",
          "[wavelet][loop][real]") {
  const test::RealRemesh real = test::real_remesh("mushroom.off", 3);
  const std::vector<Vec3> base(real.finest.begin(),
                               real.finest.begin() + real.hierarchy.vertex_count(0));
  CHECK(check_zero_detail_is_loop_subdivision(real.hierarchy, base) > 0);  // has a boundary
}

TEST_CASE("Loop vertex update: only with the Loop transform", "[wavelet][loop]") {
  test::ProceduralSurface s = test::make_surface(Surface::kSphere, 2);
  for (WaveletTransform t : {WaveletTransform::kLinear, WaveletTransform::kButterfly,
                             WaveletTransform::kButterflyNormal}) {
    INFO(wavelet_transform_name(t));
    CHECK_FALSE(is_valid_wavelet_pair(t, WaveletUpdate::kLoopVertex));
    CHECK(wavelet::analyze(t, WaveletUpdate::kLoopVertex, s.hierarchy, s.finest).status().code() ==
          StatusCode::kInvalidArgument);
    CHECK(build_level_stencil(t, s.hierarchy, 1, WaveletUpdate::kLoopVertex).status().code() ==
          StatusCode::kInvalidArgument);
    auto stencil = build_level_stencil(t, s.hierarchy, 1);
    REQUIRE(stencil.is_ok());
    CHECK(stencil.value().vertex_weights.empty());
    std::vector<Vec3> fine;
    const std::vector<Vec3> coarse(s.finest.begin(), s.finest.begin() + 12);
    const std::vector<Vec3> zero(stencil.value().new_count());
    CHECK(
        synthesize_level(stencil.value(), WaveletUpdate::kLoopVertex, coarse, zero, &fine).code() ==
        StatusCode::kInvalidArgument);
    const std::vector<ComponentSteps> steps = wavelet::derive_steps({}, 1.0, 2);
    CHECK(wavelet::encode_closed_loop(s.hierarchy, coarse, s.finest, t, WaveletUpdate::kLoopVertex,
                                      steps, 0.0)
              .status()
              .code() == StatusCode::kInvalidArgument);
  }
  CHECK(is_valid_wavelet_pair(WaveletTransform::kLoop, WaveletUpdate::kLoopVertex));
  CHECK(std::string(wavelet_update_name(WaveletUpdate::kLoopVertex)) == "loop-vertex");
}

namespace {

// Contraction r = 1 - k w of each level-(j-1) vertex under the vertex rule of level j.
std::vector<double> contractions(const LevelStencil& s) {
  std::vector<double> r(s.coarse_count);
  for (uint32_t e = 0; e < s.coarse_count; ++e) {
    const double k = s.vertex_offsets[e + 1] - s.vertex_offsets[e];
    r[e] = 1.0 - k * s.vertex_weights[e];
  }
  return r;
}

double level_bound(const ComponentSteps& s, double deadzone) {
  return (0.5 + deadzone) * std::sqrt(s.normal * s.normal + 2 * s.tangent * s.tangent);
}

struct LoopErrors {
  double rms = 0, max = 0;  // finest level vs the target, / diag
};

// Closed loop with the vertex rule; checks closed_loop.h's per-vertex bound against the
// open-loop targets and returns the finest level's error against the finest target.
LoopErrors check_closed_loop_bound(const SemiRegularHierarchy& h, const std::vector<Vec3>& finest,
                                   const std::vector<Vec3>& base, double step, double deadzone) {
  const int levels = h.levels();
  const double diag = bounding_box(finest).diagonal();
  wavelet::QuantizationOptions q;
  q.step = step;
  q.tangent_ratio = 2.0;
  q.deadzone = deadzone;
  const auto steps = wavelet::derive_steps(q, diag, levels);
  auto open = wavelet::analyze(WaveletTransform::kLoop, WaveletUpdate::kLoopVertex, h, finest);
  REQUIRE(open.is_ok());
  const auto& targets = open.value().coarse;
  auto r = wavelet::encode_closed_loop(h, base, finest, WaveletTransform::kLoop,
                                       WaveletUpdate::kLoopVertex, steps, deadzone);
  REQUIRE(r.is_ok());
  const auto& rec = r.value().reconstruction;
  auto stencil = build_level_stencil(WaveletTransform::kLoop, h, 1, WaveletUpdate::kLoopVertex);
  REQUIRE(stencil.is_ok());
  const std::vector<double> rate = contractions(stencil.value());
  // Vertices born at level i >= 1: within the largest bound of levels i..J.
  double worst_ratio = 0;
  for (int i = 1; i <= levels; ++i) {
    double bound = 0;
    for (int l = i; l <= levels; ++l) bound = std::max(bound, level_bound(steps[l], deadzone));
    for (uint32_t v = h.vertex_count(i - 1); v < h.vertex_count(i); ++v) {
      const double e = distance(rec[levels][v], finest[v]);
      REQUIRE(e <= bound * (1 + 1e-9));
      worst_ratio = std::max(worst_ratio, e / bound);
    }
  }
  CHECK(worst_ratio > 0.1);  // the bound is not vacuous
  // Base vertices: the initial error decays by r per level, mixed with quantization errors.
  double finer = 0;
  for (int l = 1; l <= levels; ++l) finer = std::max(finer, level_bound(steps[l], deadzone));
  for (uint32_t v = 0; v < h.vertex_count(0); ++v) {
    const double decay = std::pow(rate[v], levels);
    const double e0 = distance(base[v], targets[0][v]);
    REQUIRE(distance(rec[levels][v], finest[v]) <= decay * e0 + (1 - decay) * finer + 1e-12 * diag);
  }
  LoopErrors out;
  double se = 0;
  for (size_t v = 0; v < finest.size(); ++v) {
    se += squared_norm(rec[levels][v] - finest[v]);
    out.max = std::max(out.max, distance(rec[levels][v], finest[v]));
  }
  out.rms = std::sqrt(se / static_cast<double>(finest.size())) / diag;
  out.max /= diag;
  return out;
}

}  // namespace

TEST_CASE("Loop vertex closed loop: per-vertex error bound, base error contracts",
          "[wavelet][loop]") {
  for (Surface kind : {Surface::kSphere, Surface::kHeightField}) {
    test::ProceduralSurface s = test::make_surface(kind, 4);
    test::perturb(&s.finest, 0.002, 11);
    INFO(s.name);
    // The base as the stream encoder gives it today (the remesh's base vertices) and the
    // open-loop base (what the base coder should get), rounded as a coder would.
    const std::vector<Vec3> prefix(s.finest.begin(),
                                   s.finest.begin() + s.hierarchy.vertex_count(0));
    std::vector<Vec3> open =
        wavelet::analyze(WaveletTransform::kLoop, WaveletUpdate::kLoopVertex, s.hierarchy, s.finest)
            .value()
            .coarse[0];
    for (Vec3& p : open)
      p = Vec3{std::round(p.x * 1e4) / 1e4, std::round(p.y * 1e4) / 1e4,
               std::round(p.z * 1e4) / 1e4};
    const LoopErrors from_prefix =
        check_closed_loop_bound(s.hierarchy, s.finest, prefix, 1e-3, 0.2);
    const LoopErrors from_open = check_closed_loop_bound(s.hierarchy, s.finest, open, 1e-3, 0.2);
    CHECK(from_open.max <= from_prefix.max);
  }
}

TEST_CASE("Loop vertex closed loop on a real remesh (fandisk, J = 3): bound holds",
          "[wavelet][loop][real]") {
  const test::RealRemesh real = test::real_remesh("fandisk.off", 3);
  const std::vector<Vec3> open =
      wavelet::analyze(WaveletTransform::kLoop, WaveletUpdate::kLoopVertex, real.hierarchy,
                       real.finest)
          .value()
          .coarse[0];
  check_closed_loop_bound(real.hierarchy, real.finest, open, 1.0 / 2000, 0.2);
}

TEST_CASE("Loop vertex closed loop: finest error at J = 3 vs J = 5", "[wavelet][loop]") {
  // The same sphere sampled at J = 3 and J = 5, same step, base = open-loop coarse level.
  LoopErrors e[2];
  for (int pass = 0; pass < 2; ++pass) {
    const int levels = pass == 0 ? 3 : 5;
    test::ProceduralSurface s = test::make_surface(Surface::kSphere, levels);
    test::perturb(&s.finest, 0.001, 21);
    const std::vector<Vec3> open =
        wavelet::analyze(WaveletTransform::kLoop, WaveletUpdate::kLoopVertex, s.hierarchy, s.finest)
            .value()
            .coarse[0];
    e[pass] = check_closed_loop_bound(s.hierarchy, s.finest, open, 1.0 / 500, 0.0);
  }
  std::printf(
      "loop-vertex closed loop, sphere, step 1/500: J=3 rms %.3e max %.3e; "
      "J=5 rms %.3e max %.3e (/ diag)\n",
      e[0].rms, e[0].max, e[1].rms, e[1].max);
  CHECK(e[0].rms > 0);
  CHECK(e[1].rms < 1.25 * e[0].rms);
  CHECK(e[1].rms > 0.5 * e[0].rms);
}
