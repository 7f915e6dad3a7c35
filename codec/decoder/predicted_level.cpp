// StreamDecoder::predicted_positions: a level beyond the ready ones, synthesized from the
// finest ready level with every missing coefficient taken as zero (spec/FORMAT.md section 7).
#include <string>
#include <vector>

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
  std::vector<Vec3> coarse = positions_.back();
  for (int j = ready; j <= level; ++j) {
    const Status s = synthesize(j, coarse, nullptr, out);
    // Zero details from finite positions stay finite unless the prediction overflows.
    if (!s.is_ok() && s.code() != StatusCode::kMalformedInput) return s;
    if (j < level) coarse.swap(*out);
  }
  return Status::ok();
}

}  // namespace semiwave::decoder
