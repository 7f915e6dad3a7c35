// StreamDecoder::predicted_positions: a level beyond the ready ones, synthesized from the
// finest ready level with every missing coefficient taken as zero (spec/FORMAT.md section 7).
#include <string>
#include <vector>

#include "codec/common/wavelet.h"
#include "codec/decoder/stream_decoder.h"

namespace semiwave::decoder {

Status StreamDecoder::predicted_positions(int level, std::vector<Vec3>* out) const {
  const int ready = levels_ready();
  if (ready == 0 || level < 0 || level >= level_count()) {
    return Status(StatusCode::kInvalidArgument,
                  "level " + std::to_string(level) + " cannot be predicted: " +
                      std::to_string(ready) + " levels ready of " + std::to_string(level_count()));
  }
  if (level < ready) {
    *out = positions_[level];
    return Status::ok();
  }
  const auto transform = static_cast<WaveletTransform>(header_.transform);
  const auto update = static_cast<WaveletUpdate>(header_.update);
  std::vector<Vec3> coarse = positions_.back(), zeros;
  for (int j = ready; j <= level; ++j) {
    Result<LevelStencil> stencil = build_level_stencil(transform, *hierarchy_, j, update);
    if (!stencil.is_ok()) return stencil.status();
    zeros.assign(stencil.value().new_count(), Vec3{});
    SEMIWAVE_RETURN_IF_ERROR(synthesize_level(stencil.value(), update, coarse, zeros, out));
    if (j < level) coarse.swap(*out);
  }
  return Status::ok();
}

}  // namespace semiwave::decoder
