// One LEVL part's payload after its header: a single zstd frame whose content is a part
// content of the stream's coefficient coding (format/coefficient_layout.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "codec/common/status.h"

struct ZSTD_DCtx_s;

namespace semiwave::decoder {

// Decodes the frame into components[k][0, vertex_count) under `coding` (a HEAD value the
// header parser accepted). The frame must declare its content size, which must lie within
// format::part_content_size_bounds(coding, vertex_count) (checked before any allocation),
// and must span exactly `size` bytes. `scratch` is reused across calls. *layout (if given)
// receives the part's layout. kMalformedInput with zstd's or the layout's reason otherwise.
Status decode_coefficient_frame(ZSTD_DCtx_s* context, uint8_t coding, const uint8_t* frame,
                                size_t size, size_t vertex_count, std::vector<uint8_t>* scratch,
                                int32_t* const components[3], uint8_t* layout = nullptr);

}  // namespace semiwave::decoder
