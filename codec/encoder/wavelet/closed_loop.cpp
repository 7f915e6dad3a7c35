#include "codec/encoder/wavelet/closed_loop.h"

#include <string>

#include "codec/encoder/wavelet/analysis.h"
#include "codec/encoder/wavelet/quantize.h"

namespace semiwave::wavelet {
namespace {

// Edge-eighth predictions (butterfly-normal and the crease transforms, which need frames or
// tags, take no edge-eighth update).
Vec3 predict(const LevelStencil& s, const std::vector<Vec3>& even, uint32_t o) {
  return predict_new_vertex(s, LocalFrame{}, false, even.data(), o);
}

}  // namespace

Result<ClosedLoopResult> encode_closed_loop(const SemiRegularHierarchy& hierarchy,
                                            const std::vector<Vec3>& decoded_base,
                                            const std::vector<Vec3>& target,
                                            WaveletTransform transform, WaveletUpdate update,
                                            const std::vector<ComponentSteps>& steps,
                                            double deadzone) {
  const int levels = hierarchy.levels();
  if (decoded_base.size() != hierarchy.vertex_count(0) ||
      target.size() != hierarchy.vertex_count(levels)) {
    return Status(StatusCode::kInvalidArgument,
                  "closed loop: " + std::to_string(decoded_base.size()) + " base and " +
                      std::to_string(target.size()) + " target positions for a hierarchy of " +
                      std::to_string(hierarchy.vertex_count(0)) + " and " +
                      std::to_string(hierarchy.vertex_count(levels)) + " vertices");
  }
  if (steps.size() < static_cast<size_t>(levels) + 1) {
    return Status(StatusCode::kInvalidArgument,
                  "closed loop: need steps for levels 1.." + std::to_string(levels));
  }
  if (!is_valid_wavelet_pair(transform, update)) {
    return Status(StatusCode::kInvalidArgument,
                  std::string("closed loop: the ") + wavelet_transform_name(transform) +
                      " transform takes no " + wavelet_update_name(update) + " update");
  }
  if (!(deadzone >= 0.0 && deadzone < 0.5)) {
    return Status(StatusCode::kInvalidArgument,
                  "closed loop: deadzone " + std::to_string(deadzone) + " outside [0, 0.5)");
  }
  for (int j = 1; j <= levels; ++j) SEMIWAVE_RETURN_IF_ERROR(validate_steps(steps[j]));

  // Per-level targets: prefixes of the finest level without update, the open-loop
  // analysis's coarse levels with it.
  std::vector<std::vector<Vec3>> targets;
  if (update != WaveletUpdate::kNone) {
    auto decomposition = analyze(transform, update, hierarchy, target);
    if (!decomposition.is_ok()) return decomposition.status();
    targets = std::move(decomposition.value().coarse);
  }

  ClosedLoopResult result;
  result.levels.resize(levels + 1);
  result.reconstruction.resize(levels + 1);
  result.reconstruction[0] = decoded_base;
  std::vector<LocalFrame> frames;
  std::vector<uint8_t> crease;
  std::vector<Vec3> world, even, local;
  for (int j = 1; j <= levels; ++j) {
    auto stencil_or = build_level_stencil(transform, hierarchy, j, update);
    if (!stencil_or.is_ok()) return stencil_or.status();
    const LevelStencil& s = stencil_or.value();
    const std::vector<Vec3>& coarse = result.reconstruction[j - 1];
    const uint32_t base = s.coarse_count, count = s.new_count();
    world.resize(count);
    compute_frames(s, coarse, &frames, &crease);  // tags from c_hat, as the decoder's
    if (update == WaveletUpdate::kNone) {
      for (uint32_t o = 0; o < count; ++o) {
        world[o] =
            target[base + o] - predict_new_vertex(s, frames[o], crease[o] != 0, coarse.data(), o);
      }
    } else if (update == WaveletUpdate::kLoopVertex) {
      // The predict reads the decoder's c_hat, not updated: exact, no sweeps.
      for (uint32_t o = 0; o < count; ++o)
        world[o] = targets[j][base + o] - predict_new_vertex(s, frames[o], false, coarse.data(), o);
    } else {
      // Start from the open-loop details of level j, then solve
      // x_o = d_o + P(c_hat - U(d))_o by fixed-point sweeps (P U is a contraction: ~3/4).
      const std::vector<Vec3>& x = targets[j];
      for (uint32_t o = 0; o < count; ++o) world[o] = x[base + o] - predict(s, x, o);
      even.resize(base);
      for (int sweep = 0; sweep < 3; ++sweep) {
        for (uint32_t e = 0; e < base; ++e) {
          Vec3 u;
          for (uint32_t i = s.update_offsets[e]; i < s.update_offsets[e + 1]; ++i)
            u += world[s.update_details[i]];
          even[e] = coarse[e] - 0.125 * u;
        }
        for (uint32_t o = 0; o < count; ++o) world[o] = targets[j][base + o] - predict(s, even, o);
      }
    }
    local.resize(count);
    for (uint32_t o = 0; o < count; ++o) local[o] = to_local(frames[o], world[o]);
    result.levels[j] = quantize_level(local, steps[j], deadzone);
    // The decoder's path, verbatim.
    SEMIWAVE_RETURN_IF_ERROR(dequantize_level(result.levels[j], &local));
    SEMIWAVE_RETURN_IF_ERROR(synthesize_level(s, update, coarse, local, &result.reconstruction[j]));
  }
  return result;
}

}  // namespace semiwave::wavelet
