// One LEVL part's payload after its header: a single zstd frame whose content is the
// coefficient layout of format/coefficient_layout.h.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "codec/common/status.h"

struct ZSTD_DCtx_s;

namespace semiwave::decoder {

// Decodes the frame into components[k][0, vertex_count). The frame must declare its content
// size, which must not exceed format::max_packed_size(vertex_count) (checked before any
// allocation), and must span exactly `size` bytes. `scratch` is reused across calls.
// kMalformedInput with zstd's or the layout's reason otherwise.
Status decode_coefficient_frame(ZSTD_DCtx_s* context, const uint8_t* frame, size_t size,
                                size_t vertex_count, std::vector<uint8_t>* scratch,
                                int32_t* const components[3]);

}  // namespace semiwave::decoder
