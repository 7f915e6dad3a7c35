#include "codec/encoder/wavelet/analysis.h"

#include <string>

namespace semiwave::wavelet {

Status analyze_level(const LevelStencil& stencil, WaveletUpdate update,
                     const std::vector<Vec3>& fine, std::vector<Vec3>* coarse,
                     std::vector<Vec3>* local_details) {
  if (fine.size() != stencil.fine_count) {
    return Status(StatusCode::kInvalidArgument,
                  "wavelet analysis of level " + std::to_string(stencil.level) + ": got " +
                      std::to_string(fine.size()) + " positions, expected " +
                      std::to_string(stencil.fine_count));
  }
  SEMIWAVE_RETURN_IF_ERROR(check_stencil_update(stencil, update, "wavelet analysis"));
  const uint32_t base = stencil.coarse_count, count = stencil.new_count();
  coarse->assign(fine.begin(), fine.begin() + base);
  std::vector<LocalFrame> frames;
  std::vector<uint8_t> crease;
  std::vector<Vec3> world(count);
  if (update == WaveletUpdate::kNone) {
    // The coarse level is the even prefix: frames and crease tags first (the predict uses them).
    compute_frames(stencil, *coarse, &frames, &crease);
    for (uint32_t o = 0; o < count; ++o) {
      world[o] =
          fine[base + o] - predict_new_vertex(stencil, frames[o], crease[o] != 0, fine.data(), o);
    }
  } else if (update == WaveletUpdate::kLoopVertex) {
    // Undo x_e = (1 - k w) c_e + w sum x_o first (the predict used the coarse c), then predict
    // from c. 1 / (1 - k w) is up to 10 (valence 3): the coarse levels amplify fine noise.
    // (No crease transform takes an update: the tags would depend on this c.)
    for (uint32_t e = 0; e < base; ++e) {
      const double w = stencil.vertex_weights[e];
      if (w == 0.0) continue;
      const uint32_t first = stencil.vertex_offsets[e], last = stencil.vertex_offsets[e + 1];
      Vec3 sum;
      for (uint32_t i = first; i < last; ++i) sum += fine[base + stencil.vertex_details[i]];
      (*coarse)[e] = (1.0 / (1.0 - static_cast<double>(last - first) * w)) * (fine[e] - w * sum);
    }
    compute_frames(stencil, *coarse, &frames);
    for (uint32_t o = 0; o < count; ++o)
      world[o] = fine[base + o] - predict_new_vertex(stencil, frames[o], false, coarse->data(), o);
  } else {  // edge-eighth (no crease transform takes it either)
    const LocalFrame unused;
    for (uint32_t o = 0; o < count; ++o)
      world[o] = fine[base + o] - predict_new_vertex(stencil, unused, false, fine.data(), o);
    for (uint32_t e = 0; e < base; ++e) {
      Vec3 u;
      for (uint32_t i = stencil.update_offsets[e]; i < stencil.update_offsets[e + 1]; ++i)
        u += world[stencil.update_details[i]];
      (*coarse)[e] += 0.125 * u;
    }
    compute_frames(stencil, *coarse, &frames);
  }
  local_details->resize(count);
  for (uint32_t o = 0; o < count; ++o) (*local_details)[o] = to_local(frames[o], world[o]);
  return Status::ok();
}

Result<Decomposition> analyze(WaveletTransform transform, WaveletUpdate update,
                              const SemiRegularHierarchy& hierarchy,
                              const std::vector<Vec3>& finest) {
  const int levels = hierarchy.levels();
  if (finest.size() != hierarchy.vertex_count(levels)) {
    return Status(StatusCode::kInvalidArgument,
                  "wavelet analysis: " + std::to_string(finest.size()) +
                      " positions for a finest level of " +
                      std::to_string(hierarchy.vertex_count(levels)) + " vertices");
  }
  Decomposition d;
  d.coarse.resize(levels + 1);
  d.details.resize(levels + 1);
  d.coarse[levels] = finest;
  for (int j = levels; j >= 1; --j) {
    auto stencil = build_level_stencil(transform, hierarchy, j, update);
    if (!stencil.is_ok()) return stencil.status();
    SEMIWAVE_RETURN_IF_ERROR(
        analyze_level(stencil.value(), update, d.coarse[j], &d.coarse[j - 1], &d.details[j]));
  }
  return d;
}

Result<std::vector<Vec3>> synthesize(WaveletTransform transform, WaveletUpdate update,
                                     const SemiRegularHierarchy& hierarchy,
                                     const std::vector<Vec3>& base,
                                     const std::vector<std::vector<Vec3>>& details) {
  const int levels = hierarchy.levels();
  if (details.size() != static_cast<size_t>(levels) + 1) {
    return Status(StatusCode::kInvalidArgument,
                  "wavelet synthesis: need details for levels 0.." + std::to_string(levels));
  }
  std::vector<Vec3> current = base, next;
  for (int j = 1; j <= levels; ++j) {
    auto stencil = build_level_stencil(transform, hierarchy, j, update);
    if (!stencil.is_ok()) return stencil.status();
    SEMIWAVE_RETURN_IF_ERROR(synthesize_level(stencil.value(), update, current, details[j], &next));
    current.swap(next);
  }
  return current;
}

}  // namespace semiwave::wavelet
