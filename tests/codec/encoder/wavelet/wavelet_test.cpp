#include "codec/common/wavelet.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "codec/common/quantization.h"
#include "codec/encoder/wavelet/analysis.h"
#include "codec/encoder/wavelet/closed_loop.h"
#include "codec/encoder/wavelet/quantize.h"
#include "tests/codec/encoder/wavelet/fixtures.h"

using namespace semiwave;
using semiwave::test::Surface;

namespace {

const WaveletTransform kTransforms[] = {WaveletTransform::kLinear, WaveletTransform::kLoop,
                                        WaveletTransform::kButterfly,
                                        WaveletTransform::kButterflyNormal};

// butterfly-normal takes no update step, the Loop vertex rule goes with Loop only.
bool valid(WaveletTransform t, WaveletUpdate u) { return is_valid_wavelet_pair(t, u); }
const WaveletUpdate kUpdates[] = {WaveletUpdate::kNone, WaveletUpdate::kEdgeEighth,
                                  WaveletUpdate::kLoopVertex};

double max_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  REQUIRE(a.size() == b.size());
  double m = 0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, distance(a[i], b[i]));
  return m;
}

double rms_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += squared_norm(a[i] - b[i]);
  return std::sqrt(s / static_cast<double>(a.size()));
}

}  // namespace

TEST_CASE("perfect reconstruction: synthesis(analysis(M)) == M", "[wavelet]") {
  for (Surface kind : {Surface::kSphere, Surface::kTorus, Surface::kHeightField}) {
    test::ProceduralSurface s = test::make_surface(kind, 4);
    test::perturb(&s.finest, 0.01, 7);  // generic positions, not just smooth ones
    const double diag = test::bbox_diagonal(s.finest);
    for (WaveletTransform t : kTransforms) {
      for (WaveletUpdate u : kUpdates) {
        INFO(s.name << " " << wavelet_transform_name(t) << " update " << static_cast<int>(u));
        if (!valid(t, u)) {
          CHECK(wavelet::analyze(t, u, s.hierarchy, s.finest).status().code() ==
                StatusCode::kInvalidArgument);
          continue;
        }
        auto d = wavelet::analyze(t, u, s.hierarchy, s.finest);
        REQUIRE(d.is_ok());
        auto back = wavelet::synthesize(t, u, s.hierarchy, d.value().coarse[0], d.value().details);
        REQUIRE(back.is_ok());
        CHECK(max_distance(back.value(), s.finest) <= 1e-12 * diag);
        if (u == WaveletUpdate::kNone) {  // interpolating lifting: coarse levels are prefixes
          CHECK(
              std::equal(d.value().coarse[0].begin(), d.value().coarse[0].end(), s.finest.begin()));
        }
      }
    }
  }
}

TEST_CASE("synthesis is exactly invertible for arbitrary coefficients", "[wavelet]") {
  // Synthesis from random details, then analysis, gives the details back.
  test::ProceduralSurface s = test::make_surface(Surface::kHeightField, 3);
  for (WaveletTransform t : kTransforms) {
    for (WaveletUpdate u : kUpdates) {
      if (!valid(t, u)) continue;
      auto stencil = build_level_stencil(t, s.hierarchy, 3, u);
      REQUIRE(stencil.is_ok());
      std::vector<Vec3> coarse(s.finest.begin(), s.finest.begin() + s.hierarchy.vertex_count(2));
      std::vector<Vec3> details(stencil.value().new_count());
      test::perturb(&details, 0.05, 3);
      std::vector<Vec3> fine, coarse_back, details_back;
      REQUIRE(synthesize_level(stencil.value(), u, coarse, details, &fine).is_ok());
      REQUIRE(
          wavelet::analyze_level(stencil.value(), u, fine, &coarse_back, &details_back).is_ok());
      CHECK(max_distance(coarse_back, coarse) < 1e-13);
      CHECK(max_distance(details_back, details) < 1e-13);
    }
  }
}

TEST_CASE("closed loop: per-vertex error within the quantization bound", "[wavelet]") {
  const double deadzone = 0.2;
  for (Surface kind : {Surface::kSphere, Surface::kHeightField}) {
    test::ProceduralSurface s = test::make_surface(kind, 4);
    test::perturb(&s.finest, 0.002, 11);
    const double diag = test::bbox_diagonal(s.finest);
    wavelet::QuantizationOptions q;
    q.step = 1.0 / 1000;
    q.tangent_ratio = 2.0;
    q.deadzone = deadzone;
    const auto steps = wavelet::derive_steps(q, diag, 4);
    const std::vector<Vec3> base(s.finest.begin(), s.finest.begin() + s.hierarchy.vertex_count(0));
    for (WaveletTransform t : kTransforms) {
      INFO(s.name << " " << wavelet_transform_name(t));
      auto r = wavelet::encode_closed_loop(s.hierarchy, base, s.finest, t, WaveletUpdate::kNone,
                                           steps, deadzone);
      REQUIRE(r.is_ok());
      const auto& rec = r.value().reconstruction;
      for (int j = 1; j <= 4; ++j) {
        const double bound = (0.5 + deadzone) * std::sqrt(steps[j].normal * steps[j].normal +
                                                          2 * steps[j].tangent * steps[j].tangent);
        double worst = 0;
        for (uint32_t v = s.hierarchy.vertex_count(j - 1); v < s.hierarchy.vertex_count(j); ++v)
          worst = std::max(worst, distance(rec[j][v], s.finest[v]));
        CHECK(worst <= bound * (1 + 1e-9));
        CHECK(worst > 0.1 * bound);  // the bound is not vacuous: errors do come near it
        // Even vertices are unchanged by an interpolating level.
        for (uint32_t v = 0; v < s.hierarchy.vertex_count(j - 1); ++v)
          REQUIRE(rec[j][v] == rec[j - 1][v]);
      }
    }
  }
}

TEST_CASE("closed loop: the decoder's path reproduces the reconstruction bit for bit",
          "[wavelet]") {
  test::ProceduralSurface s = test::make_surface(Surface::kTorus, 3);
  test::perturb(&s.finest, 0.003, 5);
  const double diag = test::bbox_diagonal(s.finest);
  const auto steps = wavelet::derive_steps({}, diag, 3);
  for (WaveletTransform t : kTransforms) {
    for (WaveletUpdate u : kUpdates) {
      if (!valid(t, u)) continue;
      // With update, the base the decoder gets is the open-loop coarse level (rounded, as a
      // base coder would).
      std::vector<Vec3> base(s.finest.begin(), s.finest.begin() + s.hierarchy.vertex_count(0));
      if (u != WaveletUpdate::kNone) {
        base = wavelet::analyze(t, u, s.hierarchy, s.finest).value().coarse[0];
        for (Vec3& p : base)
          p = Vec3{std::round(p.x * 1e4) / 1e4, std::round(p.y * 1e4) / 1e4,
                   std::round(p.z * 1e4) / 1e4};
      }
      auto r = wavelet::encode_closed_loop(s.hierarchy, base, s.finest, t, u, steps, 0.1);
      REQUIRE(r.is_ok());
      std::vector<Vec3> current = base, next, local;
      for (int j = 1; j <= 3; ++j) {
        REQUIRE(dequantize_level(r.value().levels[j], &local).is_ok());
        REQUIRE(synthesize_level(t, s.hierarchy, j, current, local, &next, u).is_ok());
        CHECK(next == r.value().reconstruction[j]);
        current.swap(next);
      }
    }
  }
}

TEST_CASE("closed loop: finest error does not grow with the level count", "[wavelet]") {
  // The same sphere sampled at J = 3 and J = 5, same step: the closed loop's finest-level
  // error (RMS and max) stays put, and within the per-vertex bound at both depths.
  for (WaveletTransform t : kTransforms) {
    INFO(wavelet_transform_name(t));
    double rms[2], worst[2], bound = 0;
    for (int pass = 0; pass < 2; ++pass) {
      const int levels = pass == 0 ? 3 : 5;
      test::ProceduralSurface s = test::make_surface(Surface::kSphere, levels);
      test::perturb(&s.finest, 0.001, 21);
      const double diag = test::bbox_diagonal(s.finest);
      wavelet::QuantizationOptions q;
      q.step = 1.0 / 500;
      const auto steps = wavelet::derive_steps(q, diag, levels);
      bound = 0.5 * std::sqrt(3.0) * steps[1].normal / diag;
      const std::vector<Vec3> base(s.finest.begin(),
                                   s.finest.begin() + s.hierarchy.vertex_count(0));
      auto r = wavelet::encode_closed_loop(s.hierarchy, base, s.finest, t, WaveletUpdate::kNone,
                                           steps, 0.0);
      REQUIRE(r.is_ok());
      rms[pass] = rms_distance(r.value().reconstruction[levels], s.finest) / diag;
      worst[pass] = max_distance(r.value().reconstruction[levels], s.finest) / diag;
    }
    CHECK(rms[0] > 0);
    CHECK(rms[1] < 1.25 * rms[0]);
    CHECK(rms[1] > 0.8 * rms[0]);
    CHECK(worst[0] <= bound * (1 + 1e-9));
    CHECK(worst[1] <= bound * (1 + 1e-9));
  }
}

namespace {

// RMS of the normal component of every level's local details.
std::vector<double> normal_rms(const wavelet::Decomposition& d) {
  std::vector<double> out(d.details.size(), 0.0);
  for (size_t j = 1; j < d.details.size(); ++j) {
    double s = 0;
    for (const Vec3& v : d.details[j]) s += v.x * v.x;
    out[j] = std::sqrt(s / static_cast<double>(d.details[j].size()));
  }
  return out;
}

}  // namespace

TEST_CASE("smooth surfaces give vanishing fine details, noise does not", "[wavelet]") {
  // Normal components: the tangential ones also carry the (only C0 across base edges)
  // parameterization of the procedural sampling, which no predictor can remove.
  test::ProceduralSurface smooth = test::make_surface(Surface::kSphere, 5);
  test::ProceduralSurface noisy = smooth;
  test::perturb(&noisy.finest, 0.01, 9);
  for (WaveletTransform t : {WaveletTransform::kLoop, WaveletTransform::kButterfly,
                             WaveletTransform::kButterflyNormal}) {
    INFO(wavelet_transform_name(t));
    auto ds = wavelet::analyze(t, WaveletUpdate::kNone, smooth.hierarchy, smooth.finest);
    auto dn = wavelet::analyze(t, WaveletUpdate::kNone, noisy.hierarchy, noisy.finest);
    REQUIRE(ds.is_ok());
    REQUIRE(dn.is_ok());
    const std::vector<double> s = normal_rms(ds.value()), n = normal_rms(dn.value());
    // Loop's predictor is O(h^2) (4x per level), butterfly's higher order.
    const double decay = t == WaveletTransform::kLoop ? 150.0 : 1000.0;
    CHECK(s[5] < s[1] / decay);
    for (int j = 2; j <= 5; ++j) CHECK(s[j] < s[j - 1] / 3.0);
    // The perturbation (1% of the radius) keeps the noisy copy's fine details large.
    CHECK(n[5] > 5 * s[5]);
    CHECK(n[5] > n[1] / 50);
  }
}

TEST_CASE("quantizer: deadzone, sign symmetry, saturation, bound", "[wavelet]") {
  CHECK(wavelet::quantize(0.49, 1.0, 0.0) == 0);
  CHECK(wavelet::quantize(0.51, 1.0, 0.0) == 1);
  CHECK(wavelet::quantize(-0.51, 1.0, 0.0) == -1);
  CHECK(wavelet::quantize(0.65, 1.0, 0.2) == 0);
  CHECK(wavelet::quantize(0.75, 1.0, 0.2) == 1);
  CHECK(wavelet::quantize(1e300, 1.0, 0.0) == 2147483647);
  CHECK(wavelet::quantize(-1e300, 1.0, 0.0) == -2147483647);
  CHECK(wavelet::quantize(std::nan(""), 1.0, 0.0) == 0);
  for (double d = -5.0; d <= 5.0; d += 0.01234) {
    for (double theta : {0.0, 0.25, 0.45}) {
      const int32_t q = wavelet::quantize(d, 0.3, theta);
      CHECK(std::fabs(d - q * 0.3) <= max_quantization_error(0.3, theta) + 1e-15);
    }
  }
}

TEST_CASE("closed loop rejects mismatched input", "[wavelet]") {
  test::ProceduralSurface s = test::make_surface(Surface::kSphere, 2);
  const auto steps = wavelet::derive_steps({}, 1.0, 2);
  std::vector<Vec3> base(s.finest.begin(), s.finest.begin() + 12);
  auto wrong_target = wavelet::encode_closed_loop(s.hierarchy, base, base, WaveletTransform::kLoop,
                                                  WaveletUpdate::kNone, steps, 0.0);
  CHECK(wrong_target.status().code() == StatusCode::kInvalidArgument);
  std::vector<ComponentSteps> zero(3);
  auto bad_steps = wavelet::encode_closed_loop(s.hierarchy, base, s.finest, WaveletTransform::kLoop,
                                               WaveletUpdate::kNone, zero, 0.0);
  CHECK(bad_steps.status().code() == StatusCode::kInvalidArgument);
}

TEST_CASE("PSNR model: a target maps to a step that reaches it within the calibration",
          "[wavelet]") {
  // The icosphere surface, closed loop without deadzone: measured vertex-normal RMS vs the
  // model's prediction (normal error only, as the surface distance sees it).
  test::ProceduralSurface s = test::make_surface(Surface::kSphere, 4);
  test::perturb(&s.finest, 0.002, 4);
  const double diag = test::bbox_diagonal(s.finest);
  CHECK(wavelet::step_for_psnr(60) > wavelet::step_for_psnr(70));
  CHECK(wavelet::step_for_psnr(60, 0.2) < wavelet::step_for_psnr(60, 0.0));
  const wavelet::QuantizationOptions q = wavelet::recommended_quantization(1.0 / 1000);
  CHECK(q.step == 1.0 / 1000);
  CHECK(q.tangent_ratio > 1.0);
  const double step = wavelet::step_for_psnr(70.0);
  const auto steps = wavelet::derive_steps({step, 1.0, 0.0, 1.0}, diag, 4);
  const std::vector<Vec3> base(s.finest.begin(), s.finest.begin() + s.hierarchy.vertex_count(0));
  auto r = wavelet::encode_closed_loop(s.hierarchy, base, s.finest, WaveletTransform::kLinear,
                                       WaveletUpdate::kNone, steps, 0.0);
  REQUIRE(r.is_ok());
  // Normal-component error of the new vertices of the finest level, in the frames there.
  auto stencil = build_level_stencil(WaveletTransform::kLinear, s.hierarchy, 4);
  REQUIRE(stencil.is_ok());
  std::vector<LocalFrame> frames;
  compute_frames(stencil.value(), r.value().reconstruction[3], &frames);
  double se = 0;
  const uint32_t first = s.hierarchy.vertex_count(3);
  for (uint32_t o = 0; o < stencil.value().new_count(); ++o) {
    const Vec3 e = r.value().reconstruction[4][first + o] - s.finest[first + o];
    se += dot(e, frames[o].normal) * dot(e, frames[o].normal);
  }
  const double rms = std::sqrt(se / stencil.value().new_count()) / diag;
  const double psnr = 20 * std::log10(1.0 / rms);
  // Uniform noise in the normal direction: rms = step / sqrt(12), i.e. kappa = 1 here,
  // 20 log10(0.7) = -3.1 dB from the model that also averages over the surface.
  CHECK(psnr > 70.0 - 3.1 - 1.0);
  CHECK(psnr < 70.0 - 3.1 + 1.0);
}
