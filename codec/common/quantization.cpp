#include "codec/common/quantization.h"

#include <cmath>
#include <string>

namespace semiwave {

Status validate_steps(const ComponentSteps& steps) {
  if (!(std::isfinite(steps.normal) && steps.normal > 0.0) ||
      !(std::isfinite(steps.tangent) && steps.tangent > 0.0)) {
    return Status(StatusCode::kInvalidArgument,
                  "quantization steps must be finite and positive (normal " +
                      std::to_string(steps.normal) + ", tangent " + std::to_string(steps.tangent) +
                      ")");
  }
  return Status::ok();
}

Status dequantize_level(const QuantizedLevel& level, std::vector<Vec3>* local_details) {
  SEMIWAVE_RETURN_IF_ERROR(validate_steps(level.steps));
  const size_t n = level.normal.size();
  if (level.tangent.size() != n || level.bitangent.size() != n) {
    return Status(StatusCode::kInvalidArgument,
                  "quantized level: component arrays differ in length (" + std::to_string(n) +
                      ", " + std::to_string(level.tangent.size()) + ", " +
                      std::to_string(level.bitangent.size()) + ")");
  }
  local_details->resize(n);
  for (size_t i = 0; i < n; ++i) {
    (*local_details)[i] = {level.normal[i] * level.steps.normal,
                           level.tangent[i] * level.steps.tangent,
                           level.bitangent[i] * level.steps.tangent};
  }
  return Status::ok();
}

}  // namespace semiwave
