// Dequantization of wavelet coefficients (decoder side; the quantizer is in
// codec/encoder/wavelet/quantize.h). Uniform scalar quantization with a deadzone: the
// encoder sends q = sign(d) floor(|d| / step + 1/2 - deadzone) per component, the decoder
// reconstructs q * step. Steps are absolute (model units) and travel in the stream, one
// pair per level: `normal` for the normal component, `tangent` for both tangential ones.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/common/status.h"
#include "codec/common/vec3.h"

namespace semiwave {

struct ComponentSteps {
  double normal = 0.0;
  double tangent = 0.0;
};

// One level's quantized details, one int32 per new vertex and component (normal, tangent,
// bitangent), in the hierarchy's vertex order.
struct QuantizedLevel {
  ComponentSteps steps;
  std::vector<int32_t> normal, tangent, bitangent;

  size_t size() const { return normal.size(); }
};

// ok when both steps are finite and > 0 (a decoder must check what a stream claims).
Status validate_steps(const ComponentSteps& steps);

// local_details[o] = (q_n * step_n, q_t * step_t, q_b * step_t). Fails (kInvalidArgument)
// when the three arrays differ in length or the steps are invalid. Linear, resizes only.
Status dequantize_level(const QuantizedLevel& level, std::vector<Vec3>* local_details);

// Largest per-component reconstruction error the quantizer allows for |d| within range:
// (1/2 + deadzone) * step (deadzone in [0, 1/2)).
inline double max_quantization_error(double step, double deadzone) {
  return (0.5 + deadzone) * step;
}

}  // namespace semiwave
