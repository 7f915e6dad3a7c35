#include "codec/decoder/coefficient_frame.h"

#include <zstd.h>

#include <string>

#include "format/coefficient_layout.h"

namespace semiwave::decoder {

Status decode_coefficient_frame(ZSTD_DCtx* context, uint8_t coding, const uint8_t* frame,
                                size_t size, size_t vertex_count, std::vector<uint8_t>* scratch,
                                int32_t* const components[3], uint8_t* layout) {
  const unsigned long long content = ZSTD_getFrameContentSize(frame, size);
  if (content == ZSTD_CONTENTSIZE_ERROR) {
    return Status(StatusCode::kMalformedInput, "not a zstd frame");
  }
  if (content == ZSTD_CONTENTSIZE_UNKNOWN) {
    return Status(StatusCode::kMalformedInput, "zstd frame does not declare its content size");
  }
  const format::ContentSizeBounds bounds = format::part_content_size_bounds(coding, vertex_count);
  if (content > bounds.max || content < bounds.min) {
    return Status(StatusCode::kMalformedInput, "zstd content size " + std::to_string(content) +
                                                   " impossible for " +
                                                   std::to_string(vertex_count) + " vertices");
  }
  const size_t frame_size = ZSTD_findFrameCompressedSize(frame, size);
  if (ZSTD_isError(frame_size) || frame_size != size) {
    return Status(StatusCode::kMalformedInput, "zstd frame truncated or followed by extra bytes");
  }
  scratch->resize(static_cast<size_t>(content));
  const size_t got = ZSTD_decompressDCtx(context, scratch->data(), scratch->size(), frame, size);
  if (ZSTD_isError(got)) {
    return Status(StatusCode::kMalformedInput, std::string("zstd: ") + ZSTD_getErrorName(got));
  }
  if (got != content) {
    return Status(StatusCode::kMalformedInput, "zstd frame shorter than its declared size");
  }
  std::string why;
  if (!format::unpack_part_content(coding, scratch->data(), got, vertex_count, components, layout,
                                   &why)) {
    return Status(StatusCode::kMalformedInput, why);
  }
  return Status::ok();
}

}  // namespace semiwave::decoder
