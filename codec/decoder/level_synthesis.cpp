// StreamDecoder::synthesize: one level from the one below. Without a lifting update (every
// stream the encoder writes by default) the lattice path, straight from the quantized
// coefficients; with one, the explicit stencils of codec/common/wavelet.h, whose update rules
// need the per-level lists (built once, on first use).
#include <string>
#include <vector>

#include "codec/common/lattice_synthesis.h"
#include "codec/common/wavelet.h"
#include "codec/decoder/stream_decoder.h"

namespace semiwave::decoder {

Status StreamDecoder::synthesize(int level, const std::vector<Vec3>& coarse,
                                 const QuantizedLevel* quantized, std::vector<Vec3>* fine) const {
  LevelCoefficients c;
  if (quantized != nullptr) {
    c.normal = quantized->normal.data();
    c.tangent = quantized->tangent.data();
    c.bitangent = quantized->bitangent.data();
    c.steps = quantized->steps;
  }
  return synthesize(level, coarse, c, fine);
}

Status StreamDecoder::synthesize(int level, const std::vector<Vec3>& coarse,
                                 const LevelCoefficients& c, std::vector<Vec3>* fine) const {
  const auto transform = static_cast<WaveletTransform>(header_.transform);
  const auto update = static_cast<WaveletUpdate>(header_.update);
  if (lattice_synthesis_supports(transform, update)) {
    return synthesize_lattice_level(*layout_, transform, level, coarse, c, fine, threads_);
  }
  if (!hierarchy_) {
    auto h = SemiRegularHierarchy::build(layout_->base_vertex_count(), layout_->base_triangles(),
                                         layout_->levels(), limits_.max_faces);
    if (!h.is_ok()) return h.status();
    hierarchy_ = std::make_unique<SemiRegularHierarchy>(std::move(h).value());
  }
  Result<LevelStencil> stencil = build_level_stencil(transform, *hierarchy_, level, update);
  if (!stencil.is_ok()) return stencil.status();
  const size_t n = stencil.value().new_count();
  std::vector<Vec3> local(n);
  if (c.normal != nullptr) {
    QuantizedLevel q;
    q.normal.assign(c.normal, c.normal + n);
    q.tangent.assign(c.tangent, c.tangent + n);
    q.bitangent.assign(c.bitangent, c.bitangent + n);
    q.steps = c.steps;
    SEMIWAVE_RETURN_IF_ERROR(dequantize_level(q, &local));
  }
  SEMIWAVE_RETURN_IF_ERROR(synthesize_level(stencil.value(), update, coarse, local, fine));
  for (const Vec3& p : *fine) {
    if (!is_finite(p)) {
      return Status(StatusCode::kMalformedInput, "coefficients give non-finite positions");
    }
  }
  return Status::ok();
}

}  // namespace semiwave::decoder
