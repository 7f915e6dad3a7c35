// The wavelets on a real remesh: fandisk through the base domain and the remesher (J = 3).
#include "tests/codec/encoder/wavelet/real_remesh.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "codec/common/semi_regular.h"
#include "codec/common/wavelet.h"
#include "codec/encoder/wavelet/analysis.h"
#include "codec/encoder/wavelet/closed_loop.h"
#include "codec/encoder/wavelet/quantize.h"

using namespace semiwave;

using test::real_remesh;
using test::RealRemesh;

TEST_CASE("real remesh (fandisk, J = 3): reconstruction, error bound, normal energy",
          "[wavelet][real]") {
  const int levels = 3;
  const RealRemesh real = real_remesh("fandisk.off", levels);
  const SemiRegularHierarchy& hierarchy = real.hierarchy;
  const std::vector<Vec3>& finest = real.finest;
  const double diag = bounding_box(finest).diagonal();
  const std::vector<Vec3> base(finest.begin(), finest.begin() + hierarchy.vertex_count(0));

  for (WaveletTransform t :
       {WaveletTransform::kLinear, WaveletTransform::kLoop, WaveletTransform::kButterfly,
        WaveletTransform::kButterflyNormal, WaveletTransform::kLoopCrease,
        WaveletTransform::kButterflyNormalCrease}) {
    INFO(wavelet_transform_name(t));
    auto dec = wavelet::analyze(t, WaveletUpdate::kNone, hierarchy, finest);
    REQUIRE(dec.is_ok());
    auto back = wavelet::synthesize(t, WaveletUpdate::kNone, hierarchy, dec.value().coarse[0],
                                    dec.value().details);
    REQUIRE(back.is_ok());
    double worst = 0;
    for (size_t i = 0; i < finest.size(); ++i)
      worst = std::max(worst, distance(back.value()[i], finest[i]));
    CHECK(worst <= 1e-12 * diag);

    // Detail energy shrinks level over level on a real (piecewise smooth) surface.
    std::vector<double> energy(levels + 1, 0.0);
    double normal = 0, total = 0;
    for (int j = 1; j <= levels; ++j) {
      for (const Vec3& v : dec.value().details[j]) {
        energy[j] += squared_norm(v) / dec.value().details[j].size();
        normal += v.x * v.x;
        total += squared_norm(v);
      }
    }
    for (int j = 2; j <= levels; ++j) CHECK(energy[j] < energy[j - 1]);
    if (t == WaveletTransform::kLinear) CHECK(normal > 0.5 * total);  // mostly normal

    // Closed loop: every vertex within its level's bound.
    wavelet::QuantizationOptions q;
    q.step = 1.0 / 2000;
    q.tangent_ratio = 2;
    q.deadzone = 0.2;
    const auto steps = wavelet::derive_steps(q, diag, levels);
    auto coded = wavelet::encode_closed_loop(hierarchy, base, finest, t, WaveletUpdate::kNone,
                                             steps, q.deadzone);
    REQUIRE(coded.is_ok());
    const auto& rec = coded.value().reconstruction[levels];
    for (int j = 1; j <= levels; ++j) {
      const double bound = (0.5 + q.deadzone) * std::sqrt(steps[j].normal * steps[j].normal +
                                                          2 * steps[j].tangent * steps[j].tangent);
      for (uint32_t v = hierarchy.vertex_count(j - 1); v < hierarchy.vertex_count(j); ++v)
        REQUIRE(distance(rec[v], finest[v]) <= bound * (1 + 1e-9));
    }
  }
}

TEST_CASE("perfect reconstruction on remeshes of every dev mesh, with and without the updates",
          "[wavelet][real]") {
  const std::string name =
      GENERATE(as<std::string>{}, "bunny00.off", "fandisk.off", "elephant.off", "knot1.off",
               "mushroom.off", "ChineseDragon-10kv.off", "bones.off", "camel.off", "cow.off");
  INFO(name);
  const RealRemesh real = real_remesh(name, 3);
  const SemiRegularHierarchy& hierarchy = real.hierarchy;
  const std::vector<Vec3>& finest = real.finest;
  const double diag = bounding_box(finest).diagonal();
  for (WaveletTransform t :
       {WaveletTransform::kLinear, WaveletTransform::kLoop, WaveletTransform::kButterfly,
        WaveletTransform::kButterflyNormal, WaveletTransform::kLoopCrease,
        WaveletTransform::kButterflyNormalCrease}) {
    for (WaveletUpdate u :
         {WaveletUpdate::kNone, WaveletUpdate::kEdgeEighth, WaveletUpdate::kLoopVertex}) {
      if (!is_valid_wavelet_pair(t, u)) continue;
      INFO(wavelet_transform_name(t) << " + " << wavelet_update_name(u));
      auto dec = wavelet::analyze(t, u, hierarchy, finest);
      REQUIRE(dec.is_ok());
      auto back = wavelet::synthesize(t, u, hierarchy, dec.value().coarse[0], dec.value().details);
      REQUIRE(back.is_ok());
      double worst = 0;
      for (size_t i = 0; i < finest.size(); ++i) {
        worst = std::max(worst, distance(back.value()[i], finest[i]));
      }
      CHECK(worst <= 1e-12 * diag);
    }
  }
}
