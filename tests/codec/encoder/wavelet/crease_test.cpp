// Crease rules (transforms 4 and 5): tags from the coarse positions, the boundary rule on
// crease edges, Loop's vertex rule treating crease edges as boundary edges.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "codec/common/semi_regular.h"
#include "codec/common/wavelet.h"
#include "codec/encoder/mesh/procedural_meshes.h"
#include "codec/encoder/wavelet/analysis.h"
#include "codec/encoder/wavelet/closed_loop.h"
#include "codec/encoder/wavelet/quantize.h"
#include "tests/codec/encoder/wavelet/real_remesh.h"

using namespace semiwave;

namespace {

// The cube [-1, 1]^3, each square split into two triangles (ccw seen from outside): 12
// crease edges of 90 degrees, flat diagonals, corners of valence 4 and 5 (irregular stencils).
TriMesh cube() {
  TriMesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0});
  const uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

struct Cube {
  TriMesh base;
  SemiRegularHierarchy hierarchy;
  std::vector<Vec3> finest;  // linear subdivision: every vertex on the cube's surface
};

Cube subdivided_cube(int levels) {
  TriMesh base = cube();
  auto h = SemiRegularHierarchy::build(static_cast<uint32_t>(base.positions.size()), base.triangles,
                                       levels);
  REQUIRE(h.is_ok());
  std::vector<Vec3> x = base.positions, next;
  for (int j = 1; j <= levels; ++j) {
    const std::vector<Vec3> zero(h.value().vertex_count(j) - h.value().vertex_count(j - 1));
    REQUIRE(synthesize_level(WaveletTransform::kLinear, h.value(), j, x, zero, &next).is_ok());
    x.swap(next);
  }
  return {base, std::move(h).value(), x};
}

// On one of the cube's 12 edges: two coordinates at +-1.
bool on_cube_edge(const Vec3& p) {
  return (std::fabs(p.x) == 1.0) + (std::fabs(p.y) == 1.0) + (std::fabs(p.z) == 1.0) >= 2;
}

}  // namespace

TEST_CASE("crease transforms: names, pairs with updates, the frozen threshold",
          "[wavelet][crease]") {
  CHECK(std::string(wavelet_transform_name(WaveletTransform::kLoopCrease)) == "loop-crease");
  CHECK(std::string(wavelet_transform_name(WaveletTransform::kButterflyNormalCrease)) ==
        "butterfly-normal-crease");
  CHECK(has_crease_rules(WaveletTransform::kLoopCrease));
  CHECK(has_crease_rules(WaveletTransform::kButterflyNormalCrease));
  CHECK_FALSE(has_crease_rules(WaveletTransform::kButterflyNormal));
  CHECK(is_valid_wavelet_pair(WaveletTransform::kLoopCrease, WaveletUpdate::kNone));
  CHECK_FALSE(is_valid_wavelet_pair(WaveletTransform::kLoopCrease, WaveletUpdate::kLoopVertex));
  CHECK_FALSE(is_valid_wavelet_pair(WaveletTransform::kLoopCrease, WaveletUpdate::kEdgeEighth));
  CHECK(is_valid_wavelet_pair(WaveletTransform::kButterflyNormalCrease, WaveletUpdate::kNone));
  CHECK_FALSE(
      is_valid_wavelet_pair(WaveletTransform::kButterflyNormalCrease, WaveletUpdate::kEdgeEighth));
  CHECK_FALSE(
      is_valid_wavelet_pair(WaveletTransform::kButterflyNormalCrease, WaveletUpdate::kLoopVertex));
  CHECK_FALSE(is_valid_wavelet_pair(static_cast<WaveletTransform>(6), WaveletUpdate::kNone));
  CHECK(kCreaseCosine == std::sqrt(0.5));
  // Dihedral angles just under and over 45 degrees between the faces' normals.
  const Vec3 x{0, 0, 0}, y{1, 0, 0}, c{0.5, 1, 0};
  const double a = 44.0 * 3.14159265358979323846 / 180.0, b = 46.0 * 3.14159265358979323846 / 180.0;
  CHECK_FALSE(is_crease_edge(x, y, c, Vec3{0.5, -std::cos(a), std::sin(a)}));
  CHECK(is_crease_edge(x, y, c, Vec3{0.5, -std::cos(b), std::sin(b)}));
  CHECK_FALSE(is_crease_edge(x, y, c, Vec3{0.5, -1, 0}));  // flat
}

TEST_CASE("cube: the 12 edges are tagged at every level and predicted exactly",
          "[wavelet][crease]") {
  const int levels = 3;
  const Cube cb = subdivided_cube(levels);
  for (int j = 1; j <= levels; ++j) {
    INFO("level " << j);
    const std::vector<Vec3> coarse(cb.finest.begin(),
                                   cb.finest.begin() + cb.hierarchy.vertex_count(j - 1));
    auto stencil = build_level_stencil(WaveletTransform::kButterflyNormalCrease, cb.hierarchy, j);
    REQUIRE(stencil.is_ok());
    std::vector<LocalFrame> frames;
    std::vector<uint8_t> crease;
    compute_frames(stencil.value(), coarse, &frames, &crease);
    uint32_t tagged = 0;
    for (uint32_t o = 0; o < stencil.value().new_count(); ++o) {
      const Vec3& p = cb.finest[stencil.value().coarse_count + o];
      CHECK(bool(crease[o]) == on_cube_edge(p));  // the cube's edges and no other
      tagged += crease[o];
    }
    CHECK(tagged == 12u << (j - 1));  // 12 base edges, halved per level
    // Without crease rules there are no tags.
    auto plain = build_level_stencil(WaveletTransform::kButterflyNormal, cb.hierarchy, j);
    REQUIRE(plain.is_ok());
    compute_frames(plain.value(), coarse, &frames, &crease);
    CHECK(std::count(crease.begin(), crease.end(), 1) == 0);
  }

  for (WaveletTransform t :
       {WaveletTransform::kButterflyNormal, WaveletTransform::kButterflyNormalCrease,
        WaveletTransform::kLoop, WaveletTransform::kLoopCrease}) {
    INFO(wavelet_transform_name(t));
    auto dec = wavelet::analyze(t, WaveletUpdate::kNone, cb.hierarchy, cb.finest);
    REQUIRE(dec.is_ok());
    double edge_max = 0.0;
    for (int j = 1; j <= levels; ++j) {
      const uint32_t first = cb.hierarchy.vertex_count(j - 1);
      for (uint32_t o = 0; first + o < cb.hierarchy.vertex_count(j); ++o) {
        if (on_cube_edge(cb.finest[first + o]))
          edge_max = std::max(edge_max, norm(dec.value().details[j][o]));
      }
    }
    if (has_crease_rules(t)) {
      CHECK(edge_max == 0.0);  // exact: the midpoint of two edge vertices
    } else {
      CHECK(edge_max > 1e-2);  // the smooth stencils round the edges off
    }
  }
}

TEST_CASE("cube: the crease transforms refuse an update with a clear error", "[wavelet][crease]") {
  const Cube cb = subdivided_cube(2);
  for (WaveletTransform t :
       {WaveletTransform::kLoopCrease, WaveletTransform::kButterflyNormalCrease}) {
    for (WaveletUpdate u : {WaveletUpdate::kEdgeEighth, WaveletUpdate::kLoopVertex}) {
      INFO(wavelet_transform_name(t) << " + " << wavelet_update_name(u));
      auto stencil = build_level_stencil(t, cb.hierarchy, 1, u);
      REQUIRE_FALSE(stencil.is_ok());
      CHECK(stencil.status().message().find("takes no") != std::string::npos);
      CHECK_FALSE(wavelet::analyze(t, u, cb.hierarchy, cb.finest).is_ok());
    }
  }
}

TEST_CASE("fandisk remesh: crease tags on the CAD edges, closed loop within its bound",
          "[wavelet][crease][real]") {
  const int levels = 3;
  const test::RealRemesh real = test::real_remesh("fandisk.off", levels);
  const SemiRegularHierarchy& h = real.hierarchy;
  const double diag = bounding_box(real.finest).diagonal();
  // Level 2's tags (from level 1's positions): fandisk's sharp edges cross the base faces, so
  // the refined edges that follow them are tagged; far fewer than all edges.
  auto stencil = build_level_stencil(WaveletTransform::kButterflyNormalCrease, h, levels);
  REQUIRE(stencil.is_ok());
  const std::vector<Vec3> coarse(real.finest.begin(),
                                 real.finest.begin() + h.vertex_count(levels - 1));
  std::vector<LocalFrame> frames;
  std::vector<uint8_t> crease;
  compute_frames(stencil.value(), coarse, &frames, &crease);
  const auto tagged = std::count(crease.begin(), crease.end(), 1);
  CHECK(tagged > 50);
  CHECK(tagged < static_cast<long>(crease.size() / 10));

  wavelet::QuantizationOptions q;
  q.step = 1.0 / 2000;
  q.tangent_ratio = 2;
  q.deadzone = 0.2;
  const auto steps = wavelet::derive_steps(q, diag, levels);
  const std::vector<Vec3> base(real.finest.begin(), real.finest.begin() + h.vertex_count(0));
  for (WaveletTransform t :
       {WaveletTransform::kLoopCrease, WaveletTransform::kButterflyNormalCrease}) {
    INFO(wavelet_transform_name(t));
    auto coded = wavelet::encode_closed_loop(h, base, real.finest, t, WaveletUpdate::kNone, steps,
                                             q.deadzone);
    REQUIRE(coded.is_ok());
    const auto& rec = coded.value().reconstruction[levels];
    for (int j = 1; j <= levels; ++j) {
      const double bound = (0.5 + q.deadzone) * std::sqrt(steps[j].normal * steps[j].normal +
                                                          2 * steps[j].tangent * steps[j].tangent);
      for (uint32_t v = h.vertex_count(j - 1); v < h.vertex_count(j); ++v)
        REQUIRE(distance(rec[v], real.finest[v]) <= bound * (1 + 1e-9));
    }
  }
}
