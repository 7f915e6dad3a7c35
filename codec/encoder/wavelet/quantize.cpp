#include "codec/encoder/wavelet/quantize.h"

#include <cmath>

namespace semiwave::wavelet {

int32_t quantize(double d, double step, double deadzone) {
  const double m = std::floor(std::fabs(d) / step + 0.5 - deadzone);
  if (!(m > 0.0)) return 0;  // also NaN
  const double limit = 2147483647.0;
  const auto q = static_cast<int32_t>(m < limit ? m : limit);
  return d < 0 ? -q : q;
}

std::vector<ComponentSteps> derive_steps(const QuantizationOptions& options, double bbox_diagonal,
                                         int levels) {
  std::vector<ComponentSteps> steps(static_cast<size_t>(levels) + 1);
  for (int j = levels; j >= 0; --j) {
    const double s = options.step * bbox_diagonal * std::pow(options.level_ratio, levels - j);
    steps[j] = {s, s * options.tangent_ratio};
  }
  if (levels >= 1) steps[0] = steps[1];
  return steps;
}

QuantizationOptions recommended_quantization(double step) {
  QuantizationOptions q;
  q.step = step;
  q.tangent_ratio = 2.0;
  q.deadzone = 0.2;
  return q;
}

double step_for_psnr(double psnr_db, double deadzone) {
  const double kappa = 0.70 + 1.4 * deadzone;  // see quantize.h
  return std::sqrt(12.0) * std::pow(10.0, -psnr_db / 20.0) / kappa;
}

QuantizedLevel quantize_level(const std::vector<Vec3>& local_details, const ComponentSteps& steps,
                              double deadzone) {
  QuantizedLevel q;
  q.steps = steps;
  const size_t n = local_details.size();
  q.normal.resize(n);
  q.tangent.resize(n);
  q.bitangent.resize(n);
  for (size_t i = 0; i < n; ++i) {
    q.normal[i] = quantize(local_details[i].x, steps.normal, deadzone);
    q.tangent[i] = quantize(local_details[i].y, steps.tangent, deadzone);
    q.bitangent[i] = quantize(local_details[i].z, steps.tangent, deadzone);
  }
  return q;
}

}  // namespace semiwave::wavelet
