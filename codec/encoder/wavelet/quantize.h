// Quantizer (encoder side) matching the dequantizer of codec/common/quantization.h, and the
// mapping from the one user-facing knob to per-level, per-component steps.
#pragma once

#include <cstdint>
#include <vector>

#include "codec/common/quantization.h"
#include "codec/common/vec3.h"

namespace semiwave::wavelet {

// q = sign(d) floor(|d| / step + 1/2 - deadzone), saturated to +-(2^31 - 1).
// |d - q step| <= max_quantization_error(step, deadzone) while not saturated.
int32_t quantize(double d, double step, double deadzone);

struct QuantizationOptions {
  double step = 1.0 / 2048;    // normal-component step, in units of the bbox diagonal
  double tangent_ratio = 1.0;  // tangential step = tangent_ratio * normal step
  double deadzone = 0.0;       // deadzone parameter theta in [0, 1/2)
  // step_j = step * level_ratio^(J - j): 1 gives the same step on every level, which is
  // what a closed-loop interpolating transform wants for the finest level's MSE.
  double level_ratio = 1.0;
};

// Absolute steps for levels 0..levels ([0] unused, equal to [1]).
std::vector<ComponentSteps> derive_steps(const QuantizationOptions& options, double bbox_diagonal,
                                         int levels);

// The settings bench-wavelet measured best on the dev meshes (bunny00, fandisk, camel at
// J = 5): tangential step twice the normal one (tangential errors barely move the surface:
// -20% to -30% bits at equal surface PSNR), deadzone 0.2 (a few % fewer bits at equal PSNR).
// The defaults of QuantizationOptions stay the plain quantizer (the golden streams use them).
QuantizationOptions recommended_quantization(double step);

// A PSNR target (20 log10(diag / rms), dB, rms = surface distance between the decoded and the
// unquantized remesh) mapped to QuantizationOptions::step by the model
// rms = kappa * step * diag / sqrt(12), kappa = 0.70 + 1.4 * deadzone, calibrated by
// bench-wavelet on bunny00, fandisk and camel (J = 5, all transforms, steps 2^-8..2^-12,
// tangent ratios 1..4): measured kappa 0.60..0.75 at deadzone 0, 0.76..1.17 at 0.2, i.e.
// the PSNR reached is within about +-1.5 dB of the target. The remeshing error comes on top.
double step_for_psnr(double psnr_db, double deadzone = 0.0);

// Quantizes local details (normal, tangent, bitangent) of one level.
QuantizedLevel quantize_level(const std::vector<Vec3>& local_details, const ComponentSteps& steps,
                              double deadzone);

}  // namespace semiwave::wavelet
