#include "codec/encoder/wavelet/basis_energy.h"

#include <random>
#include <utility>

#include "codec/encoder/parallel/parallel_for.h"
#include "format/bitplane_coding.h"

namespace semiwave::wavelet {

Result<std::vector<double>> level_basis_energy(
    const SemiRegularHierarchy& hierarchy, WaveletTransform transform, WaveletUpdate update,
    const std::vector<QuantizedLevel>& levels,
    const std::vector<std::vector<Vec3>>& reconstruction) {
  const int J = hierarchy.levels();
  if (levels.size() != static_cast<size_t>(J) + 1 || reconstruction.size() != levels.size()) {
    return Status(StatusCode::kInvalidArgument, "basis energy: levels and reconstruction differ");
  }
  std::vector<LevelStencil> stencils;
  stencils.reserve(J + 1);
  stencils.emplace_back();
  for (int j = 1; j <= J; ++j) {
    auto s = build_level_stencil(transform, hierarchy, j, update);
    if (!s.is_ok()) return s.status();
    stencils.push_back(std::move(s).value());
  }
  std::vector<double> weights(J + 1, 1.0);
  std::mt19937 random(12345);
  std::vector<Vec3> local, coarse, fine;
  for (int j = 1; j <= J; ++j) {
    const double d = levels[j].steps.normal;
    SEMIWAVE_RETURN_IF_ERROR(dequantize_level(levels[j], &local));
    for (Vec3& l : local) l.x += (random() & 1u) ? d : -d;
    SEMIWAVE_RETURN_IF_ERROR(
        synthesize_level(stencils[j], update, reconstruction[j - 1], local, &fine));
    for (int l = j + 1; l <= J; ++l) {
      coarse.swap(fine);
      SEMIWAVE_RETURN_IF_ERROR(dequantize_level(levels[l], &local));
      SEMIWAVE_RETURN_IF_ERROR(synthesize_level(stencils[l], update, coarse, local, &fine));
    }
    double sum = 0;
    for (size_t v = 0; v < fine.size(); ++v) {
      const Vec3 e = fine[v] - reconstruction[J][v];
      sum += e.x * e.x + e.y * e.y + e.z * e.z;
    }
    weights[j] = sum / (static_cast<double>(levels[j].size()) * d * d);
  }
  return weights;
}

Result<std::vector<std::vector<double>>> level_plane_distortion(
    const SemiRegularHierarchy& hierarchy, WaveletTransform transform, WaveletUpdate update,
    const std::vector<QuantizedLevel>& levels, const std::vector<std::vector<Vec3>>& reconstruction,
    int threads, const std::vector<Vec3>& coarse_base) {
  const int J = hierarchy.levels();
  if (levels.size() != static_cast<size_t>(J) + 1 || reconstruction.size() != levels.size() ||
      (!coarse_base.empty() && (coarse_base.size() != levels[0].size() ||
                                coarse_base.size() != reconstruction[0].size()))) {
    return Status(StatusCode::kInvalidArgument,
                  "plane distortion: levels and reconstruction differ");
  }
  std::vector<LevelStencil> stencils(1);
  std::vector<std::vector<Vec3>> complete(J + 1);
  std::vector<std::vector<double>> distortion(J + 1);
  std::vector<std::pair<int, int>> items;  // (j, k) with k >= 1
  for (int j = coarse_base.empty() ? 1 : 0; j <= J; ++j) {
    if (j > 0) {
      auto s = build_level_stencil(transform, hierarchy, j, update);
      if (!s.is_ok()) return s.status();
      stencils.push_back(std::move(s).value());
      SEMIWAVE_RETURN_IF_ERROR(dequantize_level(levels[j], &complete[j]));
    }
    uint32_t largest = 0;
    for (const auto* c : {&levels[j].normal, &levels[j].tangent, &levels[j].bitangent}) {
      for (int32_t q : *c) largest = std::max(largest, format::plane_magnitude(q));
    }
    int planes = 0;  // top + 1
    while (planes < 31 && (largest >> planes) != 0) ++planes;
    distortion[j].assign(planes + 1, 0.0);
    for (int k = 1; k <= planes; ++k) items.emplace_back(j, k);
  }
  auto squared_error = [&](const std::vector<Vec3>& fine) {
    double sum = 0;
    for (size_t v = 0; v < fine.size(); ++v) {
      const Vec3 e = fine[v] - reconstruction[J][v];
      sum += e.x * e.x + e.y * e.y + e.z * e.z;
    }
    return sum;
  };
  const Status s = parallel::parallel_for(items.size(), threads, [&](size_t item) -> Status {
    const auto [j, k] = items[item];
    const QuantizedLevel& q = levels[j];
    std::vector<Vec3> local(q.size()), coarse, fine;
    if (j == 0) {  // the base at its planes down to k, then every level complete
      const double h = q.steps.normal;
      for (size_t v = 0; v < q.size(); ++v) {
        fine.push_back(coarse_base[v] + Vec3{format::plane_reconstruction(q.normal[v], k) * h,
                                             format::plane_reconstruction(q.tangent[v], k) * h,
                                             format::plane_reconstruction(q.bitangent[v], k) * h});
      }
      for (int l = 1; l <= J; ++l) {
        coarse.swap(fine);
        SEMIWAVE_RETURN_IF_ERROR(synthesize_level(stencils[l], update, coarse, complete[l], &fine));
      }
      distortion[0][k] = squared_error(fine);
      return Status::ok();
    }
    for (size_t o = 0; o < q.size(); ++o) {
      local[o] = {format::plane_reconstruction(q.normal[o], k) * q.steps.normal,
                  format::plane_reconstruction(q.tangent[o], k) * q.steps.tangent,
                  format::plane_reconstruction(q.bitangent[o], k) * q.steps.tangent};
    }
    SEMIWAVE_RETURN_IF_ERROR(
        synthesize_level(stencils[j], update, reconstruction[j - 1], local, &fine));
    for (int l = j + 1; l <= J; ++l) {
      coarse.swap(fine);
      SEMIWAVE_RETURN_IF_ERROR(synthesize_level(stencils[l], update, coarse, complete[l], &fine));
    }
    distortion[j][k] = squared_error(fine);
    return Status::ok();
  });
  if (!s.is_ok()) return s;
  return distortion;
}

}  // namespace semiwave::wavelet
